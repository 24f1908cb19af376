#pragma once
// Which of the intervals [e_0, e_1), ..., [e_{n-1}, e_n] of increasing edges
// holds x, in near-constant time: a table over uniform buckets of [e_0, e_n]
// names the interval each bucket starts in, and a short scan forward finds the
// one. The same answer as upper_bound(edges, x) - 1, clamped to [0, n - 1].
// The sampler's pdf() asks it twice per direction.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace nefbm {

class IntervalIndex {
 public:
  IntervalIndex() = default;
  // edges: n + 1 >= 2 increasing values. About two buckets per narrowest
  // interval, at most kMaxBuckets (beyond that the scans grow, the answer stays right).
  explicit IntervalIndex(std::vector<double> edges);

  int find(double x) const {
    const double t = (x - edges_.front()) * bucket_scale_;
    const int b = t > 0.0 ? static_cast<int>(std::min(t, static_cast<double>(start_.size() - 1))) : 0;  // NaN: 0
    int i = start_[b];
    while (i + 1 < intervals_ && x >= edges_[i + 1]) ++i;
    return i;
  }

  int intervals() const { return intervals_; }

  static constexpr int kMaxBuckets = 4096;

 private:
  std::vector<double> edges_;
  std::vector<int32_t> start_;  // per bucket: the interval holding its lower end
  double bucket_scale_ = 0.0;    // buckets per unit of x
  int intervals_ = 0;
};

}  // namespace nefbm
