#include "reports/report_summary.h"

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace nefbm {

namespace {

using json = nlohmann::json;

nlohmann::ordered_json files(const std::vector<ReportFile>& list, bool rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ReportFile& f : list) {
    nlohmann::ordered_json e = {{"file", f.file}, {"caption", f.caption}};
    if (rows) e["preview_rows"] = f.preview_rows;
    a.push_back(e);
  }
  return a;
}

}  // namespace

void write_summary(const std::string& dir, const ReportSummary& s) {
  nlohmann::ordered_json j = {{"kind", s.kind}, {"title", s.title}, {"summary", s.summary},
                              {"flags", nlohmann::ordered_json::array()}, {"sections", nlohmann::ordered_json::array()}};
  for (const ReportFlag& f : s.flags) j["flags"].push_back({{"level", f.level}, {"text", f.text}});
  for (const ReportSection& sec : s.sections)
    j["sections"].push_back({{"title", sec.title}, {"text", sec.text}, {"figures", files(sec.figures, false)},
                             {"tables", files(sec.tables, true)}, {"data", files(sec.data, false)}});
  write_file_atomically(dir + "/summary.json", j.dump(1) + "\n");
}

std::optional<std::string> summary_problem(const json& s) {
  if (!s.is_object()) return "not a JSON object";
  const auto type_of = [](const json& o, const char* key, json::value_t t) {
    const auto it = o.find(key);
    return it == o.end() || it->type() == t || (t == json::value_t::number_integer && it->is_number_unsigned());
  };
  using Keys = std::vector<const char*>;
  const auto strings = [&](const json& o, const Keys& keys, const std::string& where) -> std::optional<std::string> {
    for (const char* k : keys)
      if (!type_of(o, k, json::value_t::string)) return where + k + ": expected a string";
    return std::nullopt;
  };
  // An optional array whose every element passes `each` (given it and its path).
  const auto array = [&](const json& o, const char* key, const std::string& where,
                         const auto& each) -> std::optional<std::string> {
    if (!o.contains(key)) return std::nullopt;
    if (!o[key].is_array()) return where + key + ": expected an array";
    for (size_t i = 0; i < o[key].size(); ++i)
      if (auto p = each(o[key][i], where + key + "[" + std::to_string(i) + "]")) return p;
    return std::nullopt;
  };
  const auto object_with = [&](const Keys& required, const Keys& optional) {
    return [=](const json& e, const std::string& where) -> std::optional<std::string> {
      if (!e.is_object()) return where + ": expected an object";
      for (const char* k : required)
        if (!e.contains(k)) return where + "." + k + ": missing";
      if (auto p = strings(e, required, where + ".")) return p;
      return strings(e, optional, where + ".");
    };
  };
  if (auto p = strings(s, {"kind", "title"}, "")) return p;
  if (auto p = array(s, "summary", "", [](const json& e, const std::string& where) -> std::optional<std::string> {
        if (!e.is_string()) return where + ": expected a string";
        return std::nullopt;
      }))
    return p;
  if (auto p = array(s, "flags", "", object_with({"level", "text"}, {}))) return p;
  return array(s, "sections", "", [&](const json& sec, const std::string& where) -> std::optional<std::string> {
    if (!sec.is_object()) return where + ": expected an object";
    if (auto p = strings(sec, {"title", "text"}, where + ".")) return p;
    if (auto p = array(sec, "figures", where + ".", object_with({"file"}, {"caption"}))) return p;
    if (auto p = array(sec, "data", where + ".", object_with({"file"}, {"caption"}))) return p;
    return array(sec, "tables", where + ".", [&](const json& t, const std::string& w) -> std::optional<std::string> {
      if (auto p = object_with({"file"}, {"caption"})(t, w)) return p;
      if (!type_of(t, "preview_rows", json::value_t::number_integer) || t.value("preview_rows", 0) < 0)
        return w + ".preview_rows: expected a whole number, 0 or more";
      return std::nullopt;
    });
  });
}

}  // namespace nefbm
