#pragma once
// Monte Carlo directional albedo of a tabulated BRDF through its own sampler:
// the white-furnace quantity integral of f(wr, wi) cos theta_i dw_i, seen from
// theta_r, estimated as the mean of f cos / pdf.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "numeric/random.h"
#include "sampling/split_sampler.h"

namespace nefbm {

struct MonteCarloEstimate {
  double mean = 0.0;
  double stderr_ = 0.0;  // standard error of the mean
  int samples = 0;
  int invalid = 0;  // samples the strategy could not produce (counted as 0)
};

MonteCarloEstimate estimate_albedo(const SplitSampler& s, double theta_r_deg, int samples, uint64_t seed);

// The mean of `samples` values draw(u), u uniform in [0, 1)^4 from rng; a
// draw of nullopt (a sample the strategy could not produce) counts as 0 and
// as invalid. Welford's running mean and variance.
template <class Draw>
MonteCarloEstimate estimate_mean(int samples, Rng rng, Draw&& draw) {
  MonteCarloEstimate e;
  e.samples = samples;
  double mean = 0.0, m2 = 0.0;
  for (int n = 1; n <= samples; ++n) {
    const std::optional<double> v = draw(std::array<double, 4>{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
    if (!v) ++e.invalid;
    const double x = v.value_or(0.0), delta = x - mean;
    mean += delta / n;
    m2 += delta * (x - mean);
  }
  e.mean = mean;
  e.stderr_ = samples > 1 ? std::sqrt(m2 / (samples - 1) / samples) : 0.0;
  return e;
}

}  // namespace nefbm
