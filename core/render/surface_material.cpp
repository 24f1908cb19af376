#include "render/surface_material.h"

#include <algorithm>

#include "numeric/warp.h"

namespace nefbm {

double CosineSampled::pdf(const Vec3& wo, const Vec3& wi) const { return wo.z > 0.0 ? cosine_pdf(wi) : 0.0; }

SurfaceSample CosineSampled::sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& t) const {
  SurfaceSample s;
  if (!(wo.z > 0.0)) return s;
  s.wi = sample_cosine(u[0], u[1]);
  s.pdf = cosine_pdf(s.wi);
  s.f = base_.eval(wo, s.wi, t);
  s.valid = s.pdf > 0.0;
  return s;
}

Rgb LambertMaterial::eval(const Vec3& wo, const Vec3& wi, const Rgb& t) const {
  if (!(wo.z > 0.0) || !(wi.z > 0.0)) return {0, 0, 0};
  return {brdf_[0] * t[0], brdf_[1] * t[1], brdf_[2] * t[2]};
}

// The cosine is a Lambertian BRDF's own sampler.
double LambertMaterial::pdf(const Vec3& wo, const Vec3& wi) const { return CosineSampled(*this).pdf(wo, wi); }

SurfaceSample LambertMaterial::sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& t) const {
  return CosineSampled(*this).sample(wo, u, t);
}

Rgb LambertMaterial::diffuse_albedo(const Vec3&, const Rgb& t) const {
  return {albedo_[0] * t[0], albedo_[1] * t[1], albedo_[2] * t[2]};
}

TabulatedMaterial::TabulatedMaterial(std::array<Channel, 3> channels, std::shared_ptr<const ChannelModel> model)
    : channels_(std::move(channels)), model_(std::move(model)) {
  has_sampler_ = std::all_of(channels_.begin(), channels_.end(), [](const Channel& c) { return c.sampler != nullptr; });
  if (has_sampler_)
    for (int c = 0; c < 3; ++c) split_[c] = std::make_unique<SplitSampler>(*channels_[c].sampler);
}

Rgb TabulatedMaterial::eval(const Vec3& wo, const Vec3& wi, const Rgb& t) const {
  if (!(wo.z > 0.0) || !(wi.z > 0.0)) return {0, 0, 0};
  if (model_) return model_->eval(wo, wi, t);
  return eval(BrdfTable::angles(wo, wi), t);
}

Rgb TabulatedMaterial::eval(const PairAngles& angles, const Rgb& t) const {
  Rgb f{0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    const BrdfTable& table = *channels_[c].table;
    const TableCoords k = BrdfTable::coords(angles, table.resolution());
    // The texture scales the diffuse part rho_d(theta_r) only.
    f[c] = std::max(0.0, table.lookup(k) - (1.0 - t[c]) * table.rho_d_at(k.row));
  }
  return f;
}

double TabulatedMaterial::table_pdf(const TableSampler::Orientation& o, const TableSampler::Incident& in) const {
  double pdf = 0.0;
  for (int c = 0; c < 3; ++c) pdf += split_[c]->pdf(split_[c]->receiver(o), in);
  return pdf / 3.0;
}

double TabulatedMaterial::pdf(const Vec3& wo, const Vec3& wi) const {
  if (!has_sampler_) return 0.0;
  // wo's and wi's angles once for the three channels' tables.
  const TableSampler::Orientation o = TableSampler::orientation(wo);
  const double table = table_pdf(o, TableSampler::incident(o, wi));
  if (!model_) return table;
  return kModelCosineShare * cosine_pdf(wi) + (1.0 - kModelCosineShare) * table;
}

SurfaceSample TabulatedMaterial::sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& t) const {
  SurfaceSample s;
  if (!has_sampler_ || !(wo.z > 0.0)) return s;
  const TableSampler::Orientation o = TableSampler::orientation(wo);
  // With model values u[0] first picks the cosine share; what is left of it
  // (all of it with table values) picks the channel and goes on to that
  // channel's split. The cosine direction reads (u[2], u[3]), one pair of
  // the path sampler, as the split's cosine branch does.
  const double share = model_ ? kModelCosineShare : 0.0;
  double table_pdf_at = 0.0;
  if (u[0] < share) {
    s.wi = sample_cosine(u[2], u[3]);
    table_pdf_at = table_pdf(o, TableSampler::incident(o, s.wi));
  } else {
    const double u0 = (u[0] - share) / (1.0 - share);
    const int c = std::min(2, static_cast<int>(u0 * 3.0));
    const SampledDirection d = split_[c]->sample(split_[c]->receiver(o), {u0 * 3.0 - c, u[1], u[2], u[3]});
    if (!d.valid) return s;
    s.wi = d.wi;
    const TableSampler::Incident in = TableSampler::incident(o, d.wi);
    double pdf = d.pdf;  // the drawing channel's; the other two add theirs
    for (int k = 0; k < 3; ++k)
      if (k != c) pdf += split_[k]->pdf(split_[k]->receiver(o), in);
    table_pdf_at = pdf / 3.0;
  }
  if (model_) {
    s.pdf = share * cosine_pdf(s.wi) + (1.0 - share) * table_pdf_at;
    s.f = model_->eval(wo, s.wi, t);
  } else {
    s.pdf = table_pdf_at;
    // wo's polar angle from its orientation, not computed again.
    s.f = eval({o.theta_r * kDegPerRad, polar_angle(s.wi) * kDegPerRad, BrdfTable::relative_azimuth(wo, s.wi) * kDegPerRad}, t);
  }
  s.valid = s.pdf > 0.0;
  return s;
}

Rgb TabulatedMaterial::diffuse_albedo(const Vec3& wo, const Rgb& t) const {
  Rgb a{0, 0, 0};
  if (!(wo.z > 0.0)) return a;
  if (model_) return model_->diffuse_albedo(t);
  const double theta = polar_angle(wo) * kDegPerRad;
  for (int c = 0; c < 3; ++c) {
    const BrdfTable& table = *channels_[c].table;
    a[c] = kPi * t[c] * table.rho_d_at(BrdfTable::coords(theta, 0.0, 0.0, table.resolution()).row);
  }
  return a;
}

}  // namespace nefbm
