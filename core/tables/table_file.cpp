#include "tables/table_file.h"

#include <cmath>

#include "io/binary_payload.h"

namespace nefbm {

std::string serialize_table(const BrdfTable& t) {
  PayloadWriter w;
  const Resolution& r = t.resolution();
  w.put(static_cast<uint32_t>(r.m));
  w.put(static_cast<uint32_t>(r.n));
  w.put(static_cast<uint32_t>(r.r));
  w.put_array(t.values());
  return w.take();
}

std::optional<BrdfTable> parse_table(const std::string& payload) {
  PayloadReader r(payload);
  uint32_t m, n, q;
  if (!r.get(m) || !r.get(n) || !r.get(q) || m == 0 || n == 0 || q == 0 || m > 4096 || n > 4096 || q > 4096)
    return std::nullopt;
  const Resolution res{static_cast<int>(m), static_cast<int>(n), static_cast<int>(q)};
  std::vector<double> values;
  if (!r.get_array(values, res.cells()) || !r.done()) return std::nullopt;
  for (double v : values)
    if (!std::isfinite(v) || v < 0.0) return std::nullopt;
  return BrdfTable(res, std::move(values));
}

}  // namespace nefbm
