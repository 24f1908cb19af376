#pragma once
// The (t, m, s)-net property in base 2 of 2^m points of [0, 1)^s given as
// 32-bit fractions (x / 2^32): for every shape 2^d_1 x ... x 2^d_s of
// elementary intervals with d_1 + ... + d_s = m - t, each interval holds
// exactly 2^t points. t = 0 and s = 2 is the (0, m, 2)-net of a 2D pair.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nefbm::test {

// "" when the points are a net; otherwise the first shape and cell that does
// not hold 2^t points.
template <size_t S>
std::string net_defect(const std::vector<std::array<uint32_t, S>>& points, int m, int t = 0) {
  if (points.size() != (size_t{1} << m)) return "not 2^m points";
  const int q = m - t;
  std::array<int, S> d{};  // the shape: d[0 .. S - 2] counted like an odometer, d[S - 1] the rest of q
  for (;;) {
    int sum = 0;
    for (size_t j = 0; j + 1 < S; ++j) sum += d[j];
    if (sum <= q) {
      d[S - 1] = q - sum;
      std::vector<int> hits(size_t{1} << q, 0);
      for (const auto& p : points) {
        uint64_t cell = 0;
        for (size_t j = 0; j < S; ++j)
          if (d[j] > 0) cell = (cell << d[j]) | (p[j] >> (32 - d[j]));
        ++hits[cell];
      }
      for (size_t c = 0; c < hits.size(); ++c)
        if (hits[c] != 1 << t) {
          std::string shape;
          for (size_t j = 0; j < S; ++j) shape += (j ? " x 2^" : "2^") + std::to_string(d[j]);
          return "shape " + shape + ": cell " + std::to_string(c) + " holds " + std::to_string(hits[c]);
        }
    }
    size_t j = 0;
    while (j + 1 < S && ++d[j] > q) d[j++] = 0;
    if (j + 1 == S) break;
  }
  return "";
}

}  // namespace nefbm::test
