#include "sampling/alias_map.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nefbm {

namespace {
constexpr size_t kMaxEntries = size_t{1} << 32;  // indices are uint32_t
constexpr double kOneMinusEpsilon = 0x1.fffffffffffffp-1;  // the largest double below 1
}  // namespace

AliasMap::AliasMap(std::span<const double> weights) : bins_(weights.size()) {
  const size_t n = weights.size();
  if (n > kMaxEntries) throw std::invalid_argument("alias map of more than 2^32 entries");
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0)
      throw std::invalid_argument("alias map weight " + std::to_string(i) + " is negative or not finite");
    total_ += weights[i];
  }
  if (!std::isfinite(total_)) throw std::invalid_argument("alias map weights overflow");
  for (size_t i = 0; i < n; ++i) bins_[i].alias = static_cast<uint32_t>(i);  // full bins
  if (total_ == 0.0) {
    pmf_.assign(n, 0.0);
    return;
  }
  // Vose: pair each bin below the mean (small) with one above it (large).
  std::vector<double> q(n);
  std::vector<uint32_t> small, large;
  for (size_t i = 0; i < n; ++i) {
    const double p = weights[i] / total_;
    q[i] = p < DBL_MIN ? 0.0 : p * static_cast<double>(n);  // no denormals
    (q[i] < 1.0 ? small : large).push_back(static_cast<uint32_t>(i));
  }
  while (!small.empty() && !large.empty()) {
    const uint32_t l = small.back(), g = large.back();
    small.pop_back();
    large.pop_back();
    bins_[l] = {std::clamp(q[l], 0.0, 1.0), g};
    q[g] = (q[g] + q[l]) - 1.0;  // Vose's order of operations keeps the error small
    (q[g] < 1.0 ? small : large).push_back(g);
  }
  // What is left holds probability 1 up to rounding: full bins, as set above.
  recompute_pmf();
}

AliasMap AliasMap::from_parts(std::vector<Bin> bins, double total) {
  if (!std::isfinite(total) || total < 0.0) throw std::invalid_argument("alias map total out of range");
  if (bins.size() > kMaxEntries) throw std::invalid_argument("alias map of more than 2^32 entries");
  for (const Bin& b : bins)
    if (!(b.q >= 0.0 && b.q <= 1.0) || b.alias >= bins.size())
      throw std::invalid_argument("alias map bin out of range");
  AliasMap a;
  a.bins_ = std::move(bins);
  a.total_ = total;
  if (total > 0.0) a.recompute_pmf();
  else a.pmf_.assign(a.bins_.size(), 0.0);
  return a;
}

void AliasMap::recompute_pmf() {
  const size_t n = bins_.size();
  pmf_.assign(n, 0.0);
  const double inv_n = 1.0 / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) {
    pmf_[i] += bins_[i].q * inv_n;
    pmf_[bins_[i].alias] += (1.0 - bins_[i].q) * inv_n;
  }
}

AliasMap::Sample AliasMap::sample(double u) const {
  // A u outside [0, 1) (or NaN) is taken as the nearest end, never as a bin past the map.
  const double v = u > 0.0 ? std::min(u, kOneMinusEpsilon) : 0.0;
  const double n = static_cast<double>(bins_.size());
  const size_t offset = std::min(static_cast<size_t>(v * n), bins_.size() - 1);
  const double up = std::min(v * n - static_cast<double>(offset), kOneMinusEpsilon);
  const Bin& b = bins_[offset];
  if (up < b.q) return {static_cast<uint32_t>(offset), pmf_[offset], std::min(up / b.q, kOneMinusEpsilon)};
  return {b.alias, pmf_[b.alias], std::min((up - b.q) / (1.0 - b.q), kOneMinusEpsilon)};
}

}  // namespace nefbm
