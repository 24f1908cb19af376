#pragma once
// Walker's alias method with Vose's O(n) construction: draws index i with
// probability pmf(i) in constant time from one uniform number.
//
// Each bin is one 64-bit word: the index of its alias in the low bits and,
// above them, the threshold below which the bin keeps its own index, in units
// of 2^-B of the bin (B = threshold_bits(), 40 for maps of up to 2^23
// entries). pmf() is recomputed from those words, in integers, so it is the
// probability that pick() draws each index with, to rounding; it differs from
// weights / sum(weights) by less than 2^-(B+1) (4.5e-13 at B = 40).

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "numeric/branchless.h"

namespace nefbm {

class AliasMap {
 public:
  AliasMap() = default;
  // weights: finite, >= 0 (std::invalid_argument otherwise), at most 2^32
  // of them. Sums in double. All zero gives an empty map: sample() must not
  // be called on it.
  explicit AliasMap(std::span<const double> weights);

  // From the parts a cache file stores, each word checked to be in range
  // (std::invalid_argument when one is not); pmf() follows from the words.
  static AliasMap from_parts(std::vector<uint64_t> bins, double total);
  const std::vector<uint64_t>& bins() const { return bins_; }

  bool empty() const { return total_ == 0.0; }
  size_t size() const { return bins_.size(); }
  double total() const { return total_; }  // sum of the weights
  double pmf(size_t i) const { return pmf_[i]; }
  const std::vector<double>& pmf() const { return pmf_; }
  int threshold_bits() const { return threshold_bits_; }

  struct Pick {
    uint32_t index;
    double remapped;  // the unused part of u, again uniform on [0, 1)
  };
  // u uniform on [0, 1).
  Pick sample(double u) const {
    const Drawn d = locate(u);
    const double f = d.fraction * scale_;  // in threshold units, not truncated
    const double t = static_cast<double>(d.word >> alias_bits_);
    if (f < t) return {d.bin, f / t};
    return {alias(d.word), (f - t) / (scale_ - t)};
  }

  // sample(u).index without the remapped number, and without a branch on the
  // coin flip (which a branch predictor cannot learn): for hot loops. The
  // fraction's integer units are ready before the bin's word arrives, so the
  // flip costs one shift and one compare after the load.
  uint32_t pick(double u) const {
    const Drawn d = locate(u);
    // floor(f 2^B) < t exactly when f 2^B < t, t being an integer.
    const int64_t f = static_cast<int64_t>(d.fraction * scale_);
    return select_bits(static_cast<uint64_t>(f) < (d.word >> alias_bits_), d.bin, alias(d.word));
  }

  // The probabilities the bins actually produce, summed in double from the
  // words: equal to pmf() up to rounding (the self-checks compare them).
  std::vector<double> reconstruct() const;

  size_t bytes() const { return bins_.size() * (sizeof(uint64_t) + sizeof(double)); }

 private:
  struct Drawn {
    uint32_t bin;
    double fraction;  // of u within the bin, [0, 1); above 1 only when u * n rounds up to n
    uint64_t word;
  };
  Drawn locate(double u) const {
    // Through a signed integer: one conversion instruction (a size_t takes a
    // branch for values above 2^63, which a map never has).
    const double x = u * static_cast<double>(static_cast<int64_t>(bins_.size()));
    const uint32_t i = std::min(static_cast<uint32_t>(x), static_cast<uint32_t>(bins_.size() - 1));
    return {i, x - i, bins_[i]};
  }
  uint32_t alias(uint64_t word) const { return static_cast<uint32_t>(word & alias_mask_); }
  uint64_t one() const { return uint64_t{1} << threshold_bits_; }  // a whole bin, in threshold units
  // Sets the word layout for n entries.
  void set_layout(size_t n);
  // pmf_ from the words, exactly in integer units, then rounded once.
  void recompute_pmf();

  std::vector<uint64_t> bins_;
  std::vector<double> pmf_;
  double total_ = 0.0;
  int alias_bits_ = 1, threshold_bits_ = 40;
  uint64_t alias_mask_ = 1;
  double scale_ = 0x1p40;  // 2^threshold_bits_
};

}  // namespace nefbm
