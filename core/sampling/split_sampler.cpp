#include "sampling/split_sampler.h"

#include <algorithm>
#include <cmath>

#include "numeric/small_angle.h"

namespace nefbm {

double SplitSampler::diffuse_probability(const TableSampler::RowMix& mix) const {
  const double diffuse = kPi * specular_->table().rho_d_at(mix.row);
  const double residual = specular_->residual_albedo(mix);
  const double total = diffuse + residual;
  return total > 0.0 ? diffuse / total : 0.0;
}

double SplitSampler::eval(const Vec3& wr, const Vec3& wi) const {
  if (!(wr.z > 0.0) || !(wi.z > 0.0)) return 0.0;
  const BrdfTable& t = specular_->table();
  return t.lookup(BrdfTable::coords(wr, wi, t.resolution()));
}

double SplitSampler::pdf(const Vec3& wr, const Vec3& wi) const {
  if (!(wr.z > 0.0) || !(wi.z > 0.0)) return 0.0;
  const TableSampler::Receiver rc = specular_->receiver(wr);
  const double pd = diffuse_probability(rc.mix);
  return pd * cosine_pdf(wi) + (1.0 - pd) * specular_->pdf(rc, wi);
}

SampledDirection SplitSampler::sample_direction(const Vec3& wr, const std::array<double, 4>& u) const {
  SampledDirection s;
  if (!(wr.z > 0.0)) return s;
  const TableSampler::Receiver rc = specular_->receiver(wr);
  const double pd = diffuse_probability(rc.mix);
  if (u[0] < pd) {
    s.wi = sample_cosine(u[1], u[2]);
    if (!(s.wi.z > 0.0)) return s;
    s.pdf = pd * cosine_pdf(s.wi) + (1.0 - pd) * specular_->pdf(rc, s.wi);
  } else {
    const double ur = (u[0] - pd) / (1.0 - pd);
    const SampledDirection spec = specular_->sample_direction(rc, {ur, u[1], u[2], u[3]});
    if (!spec.valid) return s;
    s = spec;
    s.pdf = pd * cosine_pdf(s.wi) + (1.0 - pd) * spec.pdf;
  }
  s.valid = s.pdf > 0.0;
  return s;
}

DirectionSample SplitSampler::sample(const Vec3& wr, const std::array<double, 4>& u) const {
  const SampledDirection d = sample_direction(wr, u);
  return {d.wi, d.valid ? eval(wr, d.wi) : 0.0, d.pdf, d.valid};
}

}  // namespace nefbm
