#pragma once
// The (0, m, 2)-net property in base 2 of 2^m points of [0, 1)^2 given as
// 32-bit fractions (x / 2^32): for every shape 2^a x 2^b of elementary
// intervals with a + b = m, each interval holds exactly one point.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nefbm::test {

// "" when the points are a net; otherwise the first shape and cell that is not
// hit exactly once.
inline std::string net_defect(const std::vector<std::array<uint32_t, 2>>& points, int m) {
  if (points.size() != (size_t{1} << m)) return "not 2^m points";
  for (int a = 0; a <= m; ++a) {
    const int b = m - a;
    std::vector<int> hits(points.size(), 0);
    for (const auto& p : points) {
      const uint64_t cx = a == 0 ? 0 : p[0] >> (32 - a), cy = b == 0 ? 0 : p[1] >> (32 - b);
      ++hits[(cx << b) | cy];
    }
    for (size_t c = 0; c < hits.size(); ++c)
      if (hits[c] != 1)
        return "shape 2^" + std::to_string(a) + " x 2^" + std::to_string(b) + ": cell " + std::to_string(c) + " holds " +
               std::to_string(hits[c]);
  }
  return "";
}

}  // namespace nefbm::test
