#pragma once
// Walker's alias method with Vose's O(n) construction: draws index i with
// probability w_i / sum(w) in constant time from one uniform number.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "numeric/branchless.h"

namespace nefbm {

class AliasMap {
 public:
  AliasMap() = default;
  // weights: finite, >= 0 (std::invalid_argument otherwise). Sums in double.
  // All zero gives an empty map: sample() must not be called on it.
  explicit AliasMap(std::span<const double> weights);

  // The parts as stored in a cache file, checked for consistency
  // (std::invalid_argument when they are not).
  struct Bin {
    double prob = 1.0;  // keep this bin with this probability, else go to alias
    uint32_t alias = 0;
  };
  static AliasMap from_parts(std::vector<Bin> bins, std::vector<double> pmf, double total);
  const std::vector<Bin>& bins() const { return bins_; }

  bool empty() const { return total_ == 0.0; }
  size_t size() const { return bins_.size(); }
  double total() const { return total_; }  // sum of the weights
  double pmf(size_t i) const { return pmf_[i]; }
  const std::vector<double>& pmf() const { return pmf_; }

  struct Pick {
    uint32_t index;
    double remapped;  // the unused part of u, again uniform on [0, 1)
  };
  // u uniform on [0, 1).
  Pick sample(double u) const {
    const double x = u * static_cast<double>(bins_.size());
    uint32_t i = static_cast<uint32_t>(x);
    if (i >= bins_.size()) i = static_cast<uint32_t>(bins_.size() - 1);
    const double f = x - i;
    const Bin& b = bins_[i];
    if (f < b.prob) return {i, f / b.prob};
    return {b.alias, (f - b.prob) / (1.0 - b.prob)};
  }

  // sample(u).index without the remapped number, and without a branch on the
  // coin flip (which a branch predictor cannot learn): for hot loops.
  uint32_t pick(double u) const {
    // Through a signed integer: one conversion instruction (a size_t takes a
    // branch for values above 2^63, which a map never has).
    const double x = u * static_cast<double>(static_cast<int64_t>(bins_.size()));
    const uint32_t i = std::min(static_cast<uint32_t>(x), static_cast<uint32_t>(bins_.size() - 1));
    const Bin& b = bins_[i];
    return select_bits(x - i < b.prob, i, b.alias);
  }

  // The probabilities the (prob, alias) pairs actually produce; equal to
  // pmf() up to rounding (the self-check compares them).
  std::vector<double> reconstruct() const;

  size_t bytes() const { return bins_.size() * (sizeof(Bin) + sizeof(double)); }

 private:
  std::vector<Bin> bins_;
  std::vector<double> pmf_;
  double total_ = 0.0;
};

}  // namespace nefbm
