#include "sampling/albedo_estimate.h"

namespace nefbm {

MonteCarloEstimate estimate_albedo(const SplitSampler& s, double theta_r_deg, int samples, uint64_t seed) {
  const Vec3 wr = direction(Degrees(theta_r_deg), Degrees(0.0));
  const SplitSampler::Receiver r = s.receiver(wr);
  return estimate_mean(samples, Rng(seed, static_cast<uint64_t>(theta_r_deg * 1e6)),
                       [&](const std::array<double, 4>& u) -> std::optional<double> {
                         const SampledDirection d = s.sample(r, u);
                         if (!d.valid) return std::nullopt;
                         return s.eval(wr, d.wi) * d.wi.z / d.pdf;
                       });
}

}  // namespace nefbm
