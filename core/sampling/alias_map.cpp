#include "sampling/alias_map.h"

#include <bit>
#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nefbm {

namespace {
constexpr size_t kMaxEntries = size_t{1} << 32;  // indices are uint32_t
}  // namespace

AliasMap::Layout::Layout(size_t n) {
  if (n > kMaxEntries) throw std::invalid_argument("alias map of more than 2^32 entries");
  n_ = n;
  // n 2^B units in all must fit in 63 bits: B = 40 up to 2^23 entries. The
  // alias takes the rest of the word, which always holds an index.
  const int index_bits = std::max(1, static_cast<int>(std::bit_width(n > 0 ? n - 1 : 0)));
  threshold_bits_ = std::min(40, 63 - index_bits);
  alias_bits_ = 64 - threshold_bits_;
  alias_mask_ = (uint64_t{1} << alias_bits_) - 1;
  threshold_mask_ = ~alias_mask_;
  scale_ = std::ldexp(1.0, threshold_bits_);
}

AliasMap::AliasMap(std::span<const double> weights)
    : layout_(weights.size()), bins_(weights.size()), pmf_(weights.size(), 0.0) {
  const size_t n = weights.size();
  const int alias_bits = layout_.alias_bits();
  const uint64_t one = layout_.one();
  const double scale = layout_.scale();
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0)
      throw std::invalid_argument("alias map weight " + std::to_string(i) + " is negative or not finite");
    total_ += weights[i];
  }
  if (!std::isfinite(total_)) throw std::invalid_argument("alias map weights overflow");
  // Every bin starts as its own alias: a full bin (and an empty map's bins).
  for (size_t i = 0; i < n; ++i) bins_[i] = ((one - 1) << alias_bits) | i;
  if (total_ == 0.0) return;
  std::vector<double> q(n);
  std::vector<uint32_t> small, large;
  small.reserve(n);
  large.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double p = weights[i] / total_;
    q[i] = p < DBL_MIN ? 0.0 : p * static_cast<double>(n);  // no denormals
    (q[i] < 1.0 ? small : large).push_back(static_cast<uint32_t>(i));
  }
  while (!small.empty() && !large.empty()) {
    const uint32_t l = small.back();
    small.pop_back();
    const uint32_t g = large.back();
    large.pop_back();
    // The kept share rounded to the threshold's units (half a unit at most,
    // moved between l and g); pmf_ below counts what the rounded words draw.
    const double units = std::nearbyint(std::clamp(q[l], 0.0, 1.0) * scale);
    if (units < scale) bins_[l] = (static_cast<uint64_t>(units) << alias_bits) | g;  // else l stays full
    q[g] = (q[g] + q[l]) - 1.0;  // Vose's order of operations keeps the error small
    (q[g] < 1.0 ? small : large).push_back(g);
  }
  // What is left holds probability 1 up to rounding: full bins, as set above.
  recompute_pmf();
}

void AliasMap::recompute_pmf() {
  const size_t n = bins_.size();
  std::vector<uint64_t> units(n, 0);  // in all n * one() < 2^63
  for (size_t i = 0; i < n; ++i) {
    const uint64_t t = layout_.threshold(bins_[i]);
    units[i] += t;
    units[layout_.alias(bins_[i])] += layout_.one() - t;
  }
  const double all = static_cast<double>(n) * layout_.scale();  // exact: n < 2^33
  pmf_.resize(n);
  for (size_t i = 0; i < n; ++i) pmf_[i] = static_cast<double>(units[i]) / all;
}

AliasMap AliasMap::from_parts(std::vector<uint64_t> bins, double total) {
  if (!std::isfinite(total) || total < 0.0) throw std::invalid_argument("alias map total out of range");
  AliasMap a;
  a.layout_ = Layout(bins.size());
  for (uint64_t w : bins)
    if (a.layout_.alias(w) >= bins.size()) throw std::invalid_argument("alias map bin out of range");
  a.bins_ = std::move(bins);
  a.total_ = total;
  if (total > 0.0) a.recompute_pmf();
  else a.pmf_.assign(a.bins_.size(), 0.0);
  return a;
}

std::vector<double> AliasMap::reconstruct() const {
  const size_t n = bins_.size();
  std::vector<double> p(n, 0.0);
  if (empty()) return p;
  const double inv = 1.0 / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) {
    const double kept = static_cast<double>(layout_.threshold(bins_[i])) / layout_.scale();  // exact
    p[i] += kept * inv;
    p[layout_.alias(bins_[i])] += (1.0 - kept) * inv;
  }
  return p;
}

}  // namespace nefbm
