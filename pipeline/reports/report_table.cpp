#include "reports/report_table.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "reports/csv.h"

namespace nefbm {

namespace {

// A cell of a text column as text, of another column as an integer or a
// number; an empty cell (a value that does not exist) as null.
nlohmann::ordered_json cell_value(const std::string& text, bool is_text) {
  if (text.empty()) return nullptr;
  if (is_text) return text;
  long long i = 0;
  const char* end = text.data() + text.size();
  if (const auto [ptr, ec] = std::from_chars(text.data(), end, i); ec == std::errc() && ptr == end) return i;
  char* stop = nullptr;
  const double v = std::strtod(text.c_str(), &stop);
  if (stop == text.c_str() + text.size() && std::isfinite(v)) return v;
  return text;
}

}  // namespace

void write_table(const std::string& dir, const std::string& stem, const std::string& csv,
                 const std::set<std::string>& text_columns) {
  const std::vector<std::vector<std::string>> lines = parse_csv(csv);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (size_t r = 1; r < lines.size(); ++r) {
    const std::vector<std::string>& header = lines[0];
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (size_t i = 0; i < header.size() && i < lines[r].size(); ++i)
      row[header[i]] = cell_value(lines[r][i], text_columns.count(header[i]) > 0);
    rows.push_back(std::move(row));
  }
  write_file_atomically(dir + "/" + stem + ".csv", csv);
  write_file_atomically(dir + "/" + stem + ".json", rows.dump(1) + "\n");
}

}  // namespace nefbm
