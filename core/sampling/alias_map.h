#pragma once
// Walker's alias method with Vose's O(n) construction: draws index i with
// probability pmf(i) in constant time from one uniform number.
//
// Each bin is one 64-bit word: the threshold below which the bin keeps its
// own index in the top B bits, in units of 2^-B of the bin (B =
// threshold_bits(), 40 for maps of up to 2^23 entries), and the index of its
// alias in the 64 - B bits below. So the word without its alias bits is the
// threshold in units of 2^-64, the units of a slot's fraction: the two are
// compared with no shift (see keeps()). pmf() is recomputed from those words,
// in integers, so it is the probability that pick() draws each index with, to
// rounding; it differs from weights / sum(weights) by less than 2^-(B+1)
// (4.5e-13 at B = 40).

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "numeric/branchless.h"

namespace nefbm {

class AliasMap {
 public:
  // What depends only on the number of entries n: how a word splits into its
  // threshold and alias, and where a uniform number falls among the bins.
  // Maps of one size share it, so a caller choosing among them (the table
  // sampler's two theta_r rows) can place u before it knows which map.
  class Layout {
   public:
    Layout() : Layout(0) {}
    explicit Layout(size_t n);  // std::invalid_argument above 2^32 entries

    int alias_bits() const { return alias_bits_; }
    int threshold_bits() const { return threshold_bits_; }
    uint64_t one() const { return uint64_t{1} << threshold_bits_; }  // a whole bin, in threshold units
    uint32_t alias(uint64_t word) const { return static_cast<uint32_t>(word & alias_mask_); }
    uint64_t threshold(uint64_t word) const { return word >> alias_bits_; }
    double scale() const { return scale_; }  // one(), as a double

    // Where u, uniform on [0, 1), falls: its bin, and its fraction of the bin
    // in units of 2^-64. Both are exact, in integers: u is read in units of
    // 2^-53 (Rng::uniform()'s, so exactly; finer bits of a smaller u are
    // dropped), and bin:fraction is the 128-bit product of u 2^64 and n. The
    // bin is below n for every u in [0, 1), so it needs no clamp; and below
    // n for any other u too (1.0, or below 0), as the product of n with any
    // 64-bit integer has a high word below n: a u out of range picks a wrong
    // bin, never one past the end.
    struct Slot {
      uint32_t bin;
      uint64_t fraction;
    };
    Slot slot(double u) const {
      // Through a signed integer: one conversion instruction (an unsigned one
      // takes a branch for values above 2^63, which u 2^53 never reaches).
      const uint64_t x = static_cast<uint64_t>(static_cast<int64_t>(u * 0x1p53)) << 11;
      __extension__ using U128 = unsigned __int128;
      const U128 p = static_cast<U128>(x) * n_;
      return {static_cast<uint32_t>(p >> 64), static_cast<uint64_t>(p)};
    }
    // Whether slot s keeps its own bin of word w: f 2^B < t, in units of
    // 2^-64 (exact in integers). The same as fraction < threshold_units(w),
    // but with the alias bits set in the fraction instead of cleared in the
    // word (an alias is at most all ones there), so that it waits on the
    // word's load alone.
    bool keeps(Slot s, uint64_t w) const { return (s.fraction | alias_mask_) < w; }
    uint64_t threshold_units(uint64_t w) const { return w & threshold_mask_; }  // t 2^(64 - B)
    // The index drawn at slot s from a map's words, without a branch on the
    // coin flip (which a branch predictor cannot learn).
    uint32_t pick(const uint64_t* words, Slot s) const {
      const uint64_t w = words[s.bin];
      return select_if_below(s.fraction | alias_mask_, w, s.bin, alias(w));  // keeps(s, w)
    }

   private:
    uint64_t n_;
    int alias_bits_, threshold_bits_;  // their sum is 64
    uint64_t alias_mask_, threshold_mask_;  // the word's low alias_bits_ bits, and the rest
    double scale_;
  };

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
  int threshold_bits() const { return layout_.threshold_bits(); }

  struct Pick {
    uint32_t index;
    double remapped;  // the unused part of u, again uniform on [0, 1)
  };
  // u uniform on [0, 1).
  Pick sample(double u) const {
    const Layout::Slot s = layout_.slot(u);
    // The fraction and the threshold in units of 2^-53 of the bin, exact as
    // doubles (the fraction's low 11 bits are 0, see slot(); t < 2^B): the
    // remapped number with no rounding before its one division.
    const double f = static_cast<double>(static_cast<int64_t>(s.fraction >> 11));
    const uint64_t w = bins_[s.bin];
    const double t = static_cast<double>(static_cast<int64_t>(layout_.threshold_units(w) >> 11));
    if (layout_.keeps(s, w)) return {s.bin, f / t};
    return {layout_.alias(w), (f - t) / (0x1p53 - t)};
  }

  // sample(u).index without the remapped number and without a branch: for
  // hot loops.
  uint32_t pick(double u) const { return layout_.pick(bins_.data(), layout_.slot(u)); }

  // The probabilities the bins actually produce, summed in double from the
  // words: equal to pmf() up to rounding (the self-checks compare them).
  std::vector<double> reconstruct() const;

  size_t bytes() const { return bins_.size() * (sizeof(uint64_t) + sizeof(double)); }

 private:
  // pmf_ from the words, exactly in integer units, then rounded once.
  void recompute_pmf();

  Layout layout_;
  std::vector<uint64_t> bins_;
  std::vector<double> pmf_;
  double total_ = 0.0;
};

}  // namespace nefbm
