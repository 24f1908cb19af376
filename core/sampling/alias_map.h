#pragma once
// Walker's alias method with Vose's O(n) construction: draws index i with
// probability pmf(i) in constant time from one uniform number, as pbrt-v4's
// AliasTable does. Bin i keeps its own index with probability q and gives
// its alias otherwise; pmf() is what the bins draw (recomputed from them, so
// a map read back from a file draws and weighs exactly as the one built).

#include <cstdint>
#include <span>
#include <vector>

namespace nefbm {

class AliasMap {
 public:
  struct Bin {
    double q = 1.0;      // probability, in [0, 1], that the bin keeps its own index
    uint32_t alias = 0;  // the index it gives otherwise
  };

  AliasMap() = default;
  // weights: finite and >= 0 (std::invalid_argument otherwise), at most 2^32
  // of them. All zero gives an empty map, which sample() must not be called on.
  explicit AliasMap(std::span<const double> weights);
  // From the parts a cache file stores; std::invalid_argument when a q is
  // outside [0, 1] or an alias outside the map.
  static AliasMap from_parts(std::vector<Bin> bins, double total);

  struct Sample {
    uint32_t index;
    double pmf;       // the probability of drawing index
    double remapped;  // what is left of u, again uniform on [0, 1)
  };
  // u uniform on [0, 1).
  Sample sample(double u) const;

  bool empty() const { return total_ == 0.0; }
  size_t size() const { return bins_.size(); }
  double total() const { return total_; }  // sum of the weights
  double pmf(size_t i) const { return pmf_[i]; }
  const std::vector<double>& pmf() const { return pmf_; }
  const std::vector<Bin>& bins() const { return bins_; }

  size_t bytes() const { return bytes_for(size()); }
  static size_t bytes_for(size_t n) { return n * (sizeof(Bin) + sizeof(double)); }

 private:
  // pmf_: the probability each index is drawn with, summed from the bins.
  void recompute_pmf();

  std::vector<Bin> bins_;
  std::vector<double> pmf_;
  double total_ = 0.0;
};

}  // namespace nefbm
