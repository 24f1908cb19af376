#pragma once
// A table's alias maps as a cache payload (see io/checked_file.h for the
// header and checksum around it): per row its total and its bins' q and
// alias; the PMF follows from the bins. Parsing checks every extent.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sampling/table_sampler.h"

namespace nefbm {

// Raised whenever the maps' bytes for the same table change, so that older
// cache files are misses.
inline constexpr uint32_t kAliasFormatVersion = 7;

std::string serialize_alias_maps(const TableSampler& s);
// nullopt when the payload does not fit `table` or a bin is out of range.
std::optional<std::vector<AliasMap>> parse_alias_maps(const std::string& payload, const BrdfTable& table);

}  // namespace nefbm
