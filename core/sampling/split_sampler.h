#pragma once
// The paper's split for a tabulated BRDF: rho_d(theta_r) is sampled by the
// cosine, the specular residual by the alias maps, each chosen with the share
// of its albedo at wr. Value = the table's full BRDF; pdf = the exact mixture.

#include <array>

#include "sampling/table_sampler.h"

namespace nefbm {

// Cosine-weighted hemisphere sampling, pdf = cos theta / pi, by Malley's
// method: a uniform point of the unit disk (radius sqrt(u0), azimuth 2 pi u1)
// lifted to the hemisphere; z = sqrt(1 - u0) > 0 for u0 < 1. Inline: every
// path vertex of a Lambertian or cosine-continued path calls it.
inline Vec3 sample_cosine(double u0, double u1) {
  const SinCos a = turn_sincos(u1);
  const double r = std::sqrt(u0);
  return {r * a.cos, r * a.sin, std::sqrt(1.0 - u0)};
}
inline double cosine_pdf(const Vec3& wi) { return wi.z > 0.0 ? wi.z * (1.0 / kPi) : 0.0; }

class SplitSampler {
 public:
  explicit SplitSampler(const TableSampler& specular) : specular_(&specular) {}

  // The table's receiver at wr and the diffuse branch's probability there:
  // what sample and pdf calls at one wr share.
  struct Receiver {
    TableSampler::Receiver table;
    double diffuse = 0.0;
  };
  Receiver receiver(const TableSampler::Orientation& o) const;

  SampledDirection sample_direction(const Receiver& r, const std::array<double, 4>& u) const;
  double pdf(const Receiver& r, const TableSampler::Incident& wi) const;

  // u[0] picks diffuse or residual (and is remapped for the residual's row
  // choice); u[1..3] drive the chosen strategy. The direction and the mixture pdf.
  SampledDirection sample_direction(const Vec3& wr, const std::array<double, 4>& u) const;
  // The same with the table's BRDF there (eval's value).
  DirectionSample sample(const Vec3& wr, const std::array<double, 4>& u) const;
  double pdf(const Vec3& wr, const Vec3& wi) const;
  double eval(const Vec3& wr, const Vec3& wi) const;

  // Probability of taking the cosine (diffuse) branch at wr.
  double diffuse_probability(const TableSampler::RowMix& mix) const;

 private:
  const TableSampler* specular_;
};

}  // namespace nefbm
