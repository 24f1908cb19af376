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

SplitSampler::Receiver SplitSampler::receiver(const TableSampler::Orientation& o) const {
  Receiver r{specular_->receiver(o), 0.0};
  if (o.valid) r.diffuse = diffuse_probability(r.table.mix);
  return r;
}

double SplitSampler::pdf(const Receiver& r, const TableSampler::Incident& wi) const {
  if (!r.table.valid || !(wi.wi.z > 0.0)) return 0.0;
  return r.diffuse * cosine_pdf(wi.wi) + (1.0 - r.diffuse) * specular_->pdf(r.table, wi);
}

double SplitSampler::pdf(const Vec3& wr, const Vec3& wi) const {
  const Receiver r = receiver(TableSampler::orientation(wr));
  return pdf(r, TableSampler::incident(r.table, wi));
}

SampledDirection SplitSampler::sample_direction(const Receiver& r, const std::array<double, 4>& u) const {
  SampledDirection s;
  if (!r.table.valid) return s;
  const double pd = r.diffuse;
  if (u[0] < pd) {
    s.wi = sample_cosine(u[1], u[2]);
    if (!(s.wi.z > 0.0)) return s;
    s.pdf = pd * cosine_pdf(s.wi) + (1.0 - pd) * specular_->pdf(r.table, s.wi);
  } else {
    const double ur = (u[0] - pd) / (1.0 - pd);
    const SampledDirection spec = specular_->sample_direction(r.table, {ur, u[1], u[2], u[3]});
    if (!spec.valid) return s;
    s = spec;
    s.pdf = pd * cosine_pdf(s.wi) + (1.0 - pd) * spec.pdf;
  }
  s.valid = s.pdf > 0.0;
  return s;
}

SampledDirection SplitSampler::sample_direction(const Vec3& wr, const std::array<double, 4>& u) const {
  return sample_direction(receiver(TableSampler::orientation(wr)), u);
}

DirectionSample SplitSampler::sample(const Vec3& wr, const std::array<double, 4>& u) const {
  const SampledDirection d = sample_direction(wr, u);
  return {d.wi, d.valid ? eval(wr, d.wi) : 0.0, d.pdf, d.valid};
}

}  // namespace nefbm
