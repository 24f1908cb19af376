#include "sampling/albedo_estimate.h"

#include <cmath>

#include "numeric/random.h"

namespace nefbm {

MonteCarloEstimate estimate_albedo(const SplitSampler& s, double theta_r_deg, int samples, uint64_t seed) {
  MonteCarloEstimate e;
  e.samples = samples;
  const Vec3 wr = direction(Degrees(theta_r_deg), Degrees(0.0));
  Rng rng(seed, static_cast<uint64_t>(theta_r_deg * 1e6));
  // Welford's running mean and variance.
  double mean = 0.0, m2 = 0.0;
  const SplitSampler::Receiver r = s.receiver(wr);
  for (int n = 1; n <= samples; ++n) {
    const SampledDirection d = s.sample(r, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()});
    double x = 0.0;
    if (d.valid)
      x = s.eval(wr, d.wi) * d.wi.z / d.pdf;
    else
      ++e.invalid;
    const double delta = x - mean;
    mean += delta / n;
    m2 += delta * (x - mean);
  }
  e.mean = mean;
  e.stderr_ = samples > 1 ? std::sqrt(m2 / (samples - 1) / samples) : 0.0;
  return e;
}

}  // namespace nefbm
