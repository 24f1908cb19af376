#include "sampling/split_sampler.h"

#include "numeric/warp.h"

namespace nefbm {

SplitSampler::Receiver SplitSampler::receiver(const TableSampler::Orientation& o) const {
  Receiver r{specular_->receiver(o), 0.0};
  if (!o.valid) return r;
  const double diffuse = kPi * table().rho_d_at(r.table.mix.row);
  const double total = diffuse + specular_->residual_albedo(r.table.mix);
  r.diffuse = total > 0.0 ? diffuse / total : 0.0;
  return r;
}

double SplitSampler::pdf(const Receiver& r, const TableSampler::Incident& wi) const {
  if (!r.table.o.valid || !(wi.wi.z > 0.0)) return 0.0;
  return r.diffuse * cosine_pdf(wi.wi) + (1.0 - r.diffuse) * specular_->pdf(r.table, wi);
}

SampledDirection SplitSampler::sample(const Receiver& r, const std::array<double, 4>& u) const {
  SampledDirection s;
  if (!r.table.o.valid) return s;
  const double pd = r.diffuse;
  if (u[0] < pd) {
    s.wi = sample_cosine(u[2], u[3]);
    s.pdf = pdf(r, s.wi);
  } else {
    // The residual's own density is that of the cell it drew: no search for it.
    const SampledDirection spec = specular_->sample(r.table, {(u[0] - pd) / (1.0 - pd), u[1], u[2], u[3]});
    if (!spec.valid) return s;
    s.wi = spec.wi;
    s.pdf = pd * cosine_pdf(s.wi) + (1.0 - pd) * spec.pdf;
  }
  s.valid = s.pdf > 0.0;
  return s;
}

double SplitSampler::eval(const Vec3& wr, const Vec3& wi) const {
  if (!(wr.z > 0.0) || !(wi.z > 0.0)) return 0.0;
  return table().lookup(BrdfTable::coords(wr, wi, table().resolution()));
}

}  // namespace nefbm
