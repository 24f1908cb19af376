#pragma once
// Tables as cache payloads (see io/checked_file.h for the header and checksum
// around them). Parsing checks every extent; a payload that does not fit is
// reported, never trusted.

#include <optional>
#include <string>

#include "tables/brdf_table.h"

namespace nefbm {

// Raised whenever a table's bytes for the same key change (its layout, or
// the model's last digits), so that older cache files are misses.
inline constexpr uint32_t kTableFormatVersion = 3;

std::string serialize_table(const BrdfTable& t);
std::optional<BrdfTable> parse_table(const std::string& payload);

}  // namespace nefbm
