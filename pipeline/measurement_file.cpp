#include "measurement_file.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <string_view>

#include "io/text_file.h"
#include "util/error.h"
#include "util/hash.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

struct Field {
  std::string_view text;  // blanks around it removed
  int column;             // 1-based column of its first character
};

// A line cut at commas, each field stripped of the blanks around it.
std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> out;
  size_t start = 0;
  for (;;) {
    const size_t end = std::min(line.find(',', start), line.size());
    size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    out.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == line.size()) return out;
    start = end + 1;
  }
}

// Walks the lines of a CSV file of numbers: the header must be one of
// `headers` (each a list of column names); `row` gets each data line's
// numbers, checked finite.
void read_numeric_csv(const std::string& text, const std::string& path,
                      const std::vector<std::vector<std::string>>& headers,
                      const std::function<void(const std::vector<std::string>& header, const std::vector<double>& values,
                                               const std::vector<Field>& fields, int line)>& row) {
  std::vector<std::string> header;
  size_t pos = 0;
  int lineno = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos || line.front() == '#') continue;
    const std::vector<Field> fields = split_fields(line);
    if (header.empty()) {
      for (const Field& f : fields) header.emplace_back(f.text);
      bool known = false;
      for (const auto& h : headers) known = known || h == header;
      if (!known) {
        std::string want;
        for (const auto& h : headers) {
          std::string joined;
          for (const auto& c : h) joined += (joined.empty() ? "" : ",") + c;
          want += (want.empty() ? "" : " or ") + joined;
        }
        throw InputError({path, lineno, 1}, "header", "expected the header " + want + ", got '" + excerpt(std::string(line)) + "'");
      }
      continue;
    }
    if (fields.size() != header.size())
      throw InputError({path, lineno, fields.size() > header.size() ? fields[header.size()].column : static_cast<int>(line.size()) + 1},
                       "row", "expected " + std::to_string(header.size()) + " fields (" + std::to_string(fields.size()) + " given)");
    std::vector<double> values;
    for (size_t c = 0; c < fields.size(); ++c) {
      const std::optional<double> v = parse_number(fields[c].text);
      if (!v || !std::isfinite(*v))
        throw InputError({path, lineno, fields[c].column}, header[c],
                         "expected a finite decimal number, got '" + excerpt(std::string(fields[c].text)) + "'");
      values.push_back(*v);
    }
    row(header, values, fields, lineno);
  }
  if (header.empty()) throw InputError({path, 0, 0}, "header", "empty file: no header line");
}

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string content_hash(const std::string& text) { return hash_bytes(text.data(), text.size()).hex(); }

}  // namespace

MeasurementFile parse_measurements(const std::string& text, const std::string& path) {
  const std::vector<std::string> base{"wavelength_um", "theta_i", "theta_r", "phi", "brdf"};
  std::vector<std::vector<std::string>> headers;
  for (const char* error : {"", "sigma", "weight"})
    for (const char* other : {"", "other_model"}) {
      std::vector<std::string> h = base;
      if (*error) h.push_back(error);
      if (*other) h.push_back(other);
      headers.push_back(h);
    }
  MeasurementFile out{base_name(path), content_hash(text), {}, {}};
  read_numeric_csv(text, path, headers,
                   [&](const std::vector<std::string>& header, const std::vector<double>& v,
                       const std::vector<Field>& f, int line) {
                     MeasurementRow r{line, v[0], v[1], v[2], v[3], v[4]};
                     if (!(r.wavelength_um > 0)) throw InputError({path, line, f[0].column}, "wavelength_um", "must be > 0 um");
                     for (int c : {1, 2})
                       if (std::fabs(v[c]) > 90.0)
                         throw InputError({path, line, f[c].column}, header[c],
                                          "must lie in [-90, 90] deg (a negative angle is on the far side of the normal)");
                     for (size_t c = 5; c < header.size(); ++c) {
                       if (!(v[c] > 0)) throw InputError({path, line, f[c].column}, header[c], "must be > 0");
                       (header[c] == "sigma" ? r.sigma : header[c] == "weight" ? r.weight : r.other_model) = v[c];
                     }
                     (r.brdf > 0 ? out.rows : out.left_out).push_back(r);
                   });
  if (out.rows.empty()) throw InputError({path, 0, 0}, "brdf", "no row with a positive BRDF: nothing to fit");
  return out;
}

MeasurementFile read_measurements(const std::string& path) { return parse_measurements(read_text_file(path), path); }

DhrFile parse_dhr(const std::string& text, const std::string& path) {
  DhrFile out{base_name(path), content_hash(text), {}, std::nullopt};
  read_numeric_csv(text, path, {{"wavelength_um", "dhr"}, {"wavelength_um", "dhr", "incidence_deg"}},
                   [&](const std::vector<std::string>&, const std::vector<double>& v, const std::vector<Field>& f, int line) {
                     if (!(v[0] > 0)) throw InputError({path, line, f[0].column}, "wavelength_um", "must be > 0 um");
                     if (!out.samples.empty() && !(v[0] > out.samples.back().wavelength_um))
                       throw InputError({path, line, f[0].column}, "wavelength_um", "wavelengths must increase strictly");
                     if (v[1] < 0 || v[1] > 1) throw InputError({path, line, f[1].column}, "dhr", "must lie in [0, 1]");
                     if (v.size() == 3) {
                       if (v[2] < 0 || !(v[2] < 90))
                         throw InputError({path, line, f[2].column}, "incidence_deg", "must lie in [0, 90) deg");
                       if (out.incidence_deg && *out.incidence_deg != v[2])
                         throw InputError({path, line, f[2].column}, "incidence_deg", "must be the same on every row");
                       out.incidence_deg = v[2];
                     }
                     out.samples.push_back({v[0], v[1]});
                   });
  if (out.samples.empty()) throw InputError({path, 0, 0}, "dhr", "no DHR row");
  return out;
}

DhrFile read_dhr(const std::string& path) { return parse_dhr(read_text_file(path), path); }

}  // namespace nefbm
