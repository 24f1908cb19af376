#include "run_history.h"

#include <ctime>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/text_file.h"
#include "reports/run_folder.h"
#include "text_format.h"
#include "util/error.h"

namespace nefbm {

namespace {

using json = nlohmann::json;

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

// A CSV field (RFC 4180): quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char ch : v) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

json optional_json(const std::optional<std::string>& text) {
  return text ? json::parse(*text, nullptr, false) : json();
}

}  // namespace

std::vector<HistoryRow> read_run_history(const std::string& job_dir) {
  const std::string path = job_dir + "/history.json";
  const json j = optional_json(read_file_if_present(path));
  std::vector<HistoryRow> rows;
  if (j.is_null()) return rows;
  if (!j.is_array()) throw InputError({path, 0, 0}, "history", "not a JSON array of runs");
  for (const json& e : j) {
    if (!e.is_object() || !e.contains("run_id") || !e["run_id"].is_string())
      throw InputError({path, 0, 0}, "history", "a row without a run_id");
    HistoryRow r;
    r.run_id = e["run_id"].get<std::string>();
    r.date = e.value("date", std::string());
    r.seconds = e.value("seconds", 0.0);
    r.samples = e.value("samples", 0.0);
    r.images = e.value("images", 0);
    r.ok = e.value("ok", false);
    if (e.contains("changes") && e["changes"].is_number_integer()) r.changes = e["changes"].get<int>();
    r.baseline = e.value("baseline", std::string());
    rows.push_back(std::move(r));
  }
  return rows;
}

void record_run_history(const std::string& job_dir, const std::string& run_id) {
  std::vector<HistoryRow> rows = read_run_history(job_dir);
  const std::string run = job_dir + "/" + run_id;
  const json m = optional_json(read_file_if_present(run + "/manifest.json"));
  const json c = optional_json(read_file_if_present(run + "/compare/comparison.json"));
  HistoryRow r;
  r.run_id = run_id;
  r.date = now_utc();
  if (m.is_object()) {
    r.seconds = m.value("seconds", 0.0);
    r.ok = m.value("ok", false);
    if (m.contains("renders") && m["renders"].is_array())
      for (const json& e : m["renders"]) {
        r.samples += e.value("samples", 0.0);
        ++r.images;
      }
  }
  if (c.is_object() && c.contains("baseline") && c["baseline"].is_string()) {
    r.baseline = c["baseline"].get<std::string>();
    int n = 0;
    for (const json& i : c.value("images", json::array())) n += i.value("changed", false);
    n += static_cast<int>(c.value("materials", json::array()).size());
    r.changes = n;
  }
  bool replaced = false;
  for (HistoryRow& old : rows)
    if (old.run_id == run_id) old = r, replaced = true;
  if (!replaced) rows.push_back(r);

  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  std::string csv = "run_id,date,seconds,samples,images,ok,changes,baseline\n";
  for (const HistoryRow& h : rows) {
    nlohmann::ordered_json e = {{"run_id", h.run_id}, {"date", h.date}, {"seconds", h.seconds}, {"samples", h.samples},
                                {"images", h.images}, {"ok", h.ok}};
    e["changes"] = h.changes ? nlohmann::ordered_json(*h.changes) : nlohmann::ordered_json();
    e["baseline"] = h.baseline;
    out.push_back(e);
    csv += csv_field(h.run_id) + "," + h.date + "," + format("%.6g,%.0f,%d,", h.seconds, h.samples, h.images) +
           (h.ok ? "true" : "false") + "," + (h.changes ? std::to_string(*h.changes) : "") + "," + csv_field(h.baseline) + "\n";
  }
  write_file_atomically(job_dir + "/history.json", out.dump(1) + "\n");
  write_file_atomically(job_dir + "/history.csv", csv);
}

}  // namespace nefbm
