#include "numeric/interval_index.h"

#include <cmath>
#include <stdexcept>

namespace nefbm {

IntervalIndex::IntervalIndex(std::vector<double> edges) : edges_(std::move(edges)) {
  intervals_ = static_cast<int>(edges_.size()) - 1;
  if (intervals_ < 1) throw std::invalid_argument("an interval index needs at least two edges");
  double narrowest = edges_.back() - edges_.front();
  for (int i = 0; i < intervals_; ++i) {
    const double w = edges_[i + 1] - edges_[i];
    if (!(w >= 0.0)) throw std::invalid_argument("interval edges must increase");
    if (w > 0.0) narrowest = std::min(narrowest, w);
  }
  const double span = edges_.back() - edges_.front();
  if (!(span > 0.0) || !std::isfinite(span)) throw std::invalid_argument("interval edges span nothing");
  const double wanted = std::ceil(2.0 * span / narrowest);
  const int buckets = static_cast<int>(std::clamp(wanted, 1.0, static_cast<double>(kMaxBuckets)));
  bucket_scale_ = buckets / span;
  start_.resize(buckets);
  int i = 0;
  for (int b = 0; b < buckets; ++b) {
    // The bucket's lower end, as find() maps x to buckets (it may round: the
    // scan from one interval early still ends right, so start no later).
    const double lo = edges_.front() + b / bucket_scale_;
    while (i + 1 < intervals_ && lo >= edges_[i + 1]) ++i;
    start_[b] = std::max(0, i - 1);
  }
}

}  // namespace nefbm
