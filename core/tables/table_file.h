#pragma once
// Tables and alias maps as cache payloads (see io/checked_file.h for the
// header and checksum around them). Parsing checks every extent; a payload
// that does not fit is reported, never trusted.

#include <optional>
#include <string>

#include "sampling/table_sampler.h"
#include "tables/brdf_table.h"

namespace nefbm {

// 2: the model's Cauchy albedo for s >> tan theta and Gaussian lobes of tiny s
// are exact (their last digits changed), so tables of 1 are not these.
inline constexpr uint32_t kTableFormatVersion = 2;
// 2: one 64-bit word a bin, no pmf (it follows from the words); 3: weights of
// the interpolated residual (table_sampler.h), so maps of 2 are not these;
// 4: the threshold in a word's top bits (alias_map.h), so words of 3 are not these.
inline constexpr uint32_t kAliasFormatVersion = 4;

std::string serialize_table(const BrdfTable& t);
std::optional<BrdfTable> parse_table(const std::string& payload);

std::string serialize_alias_maps(const TableSampler& s);
// nullopt when the payload does not fit `table` or its maps are inconsistent.
std::optional<std::vector<AliasMap>> parse_alias_maps(const std::string& payload, const BrdfTable& table);

}  // namespace nefbm
