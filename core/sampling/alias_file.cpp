#include "sampling/alias_file.h"

#include <stdexcept>

#include "io/binary_payload.h"

namespace nefbm {

std::string serialize_alias_maps(const TableSampler& s) {
  PayloadWriter w;
  w.put(static_cast<uint32_t>(s.rows().size()));
  for (const AliasMap& a : s.rows()) {
    w.put(a.total());
    w.put(static_cast<uint32_t>(a.size()));
    for (const AliasMap::Bin& b : a.bins()) {
      w.put(b.q);
      w.put(b.alias);
    }
  }
  return w.take();
}

std::optional<std::vector<AliasMap>> parse_alias_maps(const std::string& payload, const BrdfTable& table) {
  const Resolution& res = table.resolution();
  const size_t cells = TableSampler::row_cells(res);
  PayloadReader r(payload);
  uint32_t rows;
  if (!r.get(rows) || rows != static_cast<uint32_t>(res.m)) return std::nullopt;
  std::vector<AliasMap> maps;
  try {
    for (uint32_t i = 0; i < rows; ++i) {
      double total;
      uint32_t n;
      if (!r.get(total) || !r.get(n) || n != cells) return std::nullopt;
      std::vector<AliasMap::Bin> bins(n);
      for (AliasMap::Bin& b : bins)
        if (!r.get(b.q) || !r.get(b.alias)) return std::nullopt;
      maps.push_back(AliasMap::from_parts(std::move(bins), total));
    }
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  if (!r.done()) return std::nullopt;
  return maps;
}

}  // namespace nefbm
