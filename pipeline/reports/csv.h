#pragma once
// CSV text (RFC 4180) as rows of fields.

#include <string>
#include <vector>

namespace nefbm {

// Rows split at LF, CR or CRLF, fields at commas. A field that starts with a
// double quote runs to the closing quote and may hold commas, line breaks and
// doubled quotes ("" for "). A last line without a line break is a row.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

}  // namespace nefbm
