#include "render/lights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "numeric/small_angle.h"
#include "render/frame.h"
#include "util/angle.h"

namespace nefbm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Uniform direction in the cone of half-angle acos(cos_max) about +z.
Vec3 sample_cone(double cos_max, double u0, double u1) {
  const double c = 1.0 - u0 * (1.0 - cos_max);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const SinCos phi = turn_sincos(u1);
  return {s * phi.cos, s * phi.sin, c};
}

// Lat-long mapping: +z up; u along azimuth, v from the zenith (row 0) down.
Vec3 latlong_direction(double u, double v) {
  const SinCos phi = turn_sincos(u);
  const double theta = kPi * v, sin_t = std::sin(theta);
  return {sin_t * phi.cos, sin_t * phi.sin, std::cos(theta)};
}
}  // namespace

Light::Light(const LightSpec& spec, std::shared_ptr<const Image> env_map) : spec_(spec), map_(std::move(env_map)) {
  if (const auto* q = std::get_if<QuadLight>(&spec)) {
    kind_ = Kind::quad;
    const Vec3 n = cross(q->edge_u, q->edge_v);
    area_ = length(n);
    normal_ = (1.0 / area_) * n;
  } else if (std::holds_alternative<SphereLight>(spec)) {
    kind_ = Kind::sphere;
  } else if (const auto* s = std::get_if<SunLight>(&spec)) {
    kind_ = Kind::sun;
    sun_dir_ = normalize(s->direction);
    const double half = 0.5 * s->angular_diameter_deg * kRadPerDeg;
    cos_half_ = std::cos(half);
    sun_pdf_ = 1.0 / (2.0 * kPi * (1.0 - cos_half_));
    // Irradiance facing the sun from a uniform disc of angular radius h is L pi sin^2 h.
    const double k = 1.0 / (kPi * std::sin(half) * std::sin(half));
    sun_radiance_ = {s->irradiance[0] * k, s->irradiance[1] * k, s->irradiance[2] * k};
  } else if (std::holds_alternative<PointLight>(spec)) {
    kind_ = Kind::point;
  } else {
    kind_ = Kind::environment;
    if (map_) {
      std::vector<double> w(static_cast<size_t>(map_->width) * map_->height);
      for (int y = 0; y < map_->height; ++y) {
        const double sin_t = std::sin(kPi * (y + 0.5) / map_->height);
        for (int x = 0; x < map_->width; ++x) {
          const float* px = &map_->rgb[3 * (static_cast<size_t>(y) * map_->width + x)];
          w[static_cast<size_t>(y) * map_->width + x] = (0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]) * sin_t;
        }
      }
      map_pixels_ = AliasMap(w);
    }
  }
}

LightSample Light::sample(const Vec3& p, double u0, double u1) const {
  LightSample s;
  switch (kind_) {
    case Kind::quad: {
      const QuadLight& q = std::get<QuadLight>(spec_);
      const Vec3 x = q.corner + u0 * q.edge_u + u1 * q.edge_v;
      const Vec3 d = x - p;
      s.distance = length(d);
      if (!(s.distance > 0.0)) return s;
      s.wi = (1.0 / s.distance) * d;
      const double cos_l = -dot(s.wi, normal_);
      if (!(cos_l > 0.0)) return s;  // the back of a one-sided emitter
      s.radiance = q.radiance;
      s.pdf = s.distance * s.distance / (cos_l * area_);
      break;
    }
    case Kind::sphere: {
      const SphereLight& sp = std::get<SphereLight>(spec_);
      const Vec3 to_c = sp.center - p;
      const double dc = length(to_c);
      if (!(dc > sp.radius)) return s;
      const double sin_max = sp.radius / dc;
      const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin_max * sin_max));
      const Frame f((1.0 / dc) * to_c);
      s.wi = f.to_world(sample_cone(cos_max, u0, u1));
      // Distance to the sphere along wi (nearest root).
      const double b = dot(s.wi, to_c);
      const double disc = b * b - (dc * dc - sp.radius * sp.radius);
      s.distance = b - std::sqrt(std::max(0.0, disc));
      s.radiance = sp.radiance;
      s.pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max));
      break;
    }
    case Kind::sun: {
      const Frame f(sun_dir_);
      s.wi = f.to_world(sample_cone(cos_half_, u0, u1));
      s.distance = kInf;
      s.radiance = sun_radiance_;
      s.pdf = sun_pdf_;
      break;
    }
    case Kind::point: {
      const PointLight& pl = std::get<PointLight>(spec_);
      const Vec3 d = pl.position - p;
      const double d2 = dot(d, d);
      if (!(d2 > 0.0)) return s;
      s.distance = std::sqrt(d2);
      const double inv_d2 = 1.0 / d2;
      s.wi = (s.distance * inv_d2) * d;  // one division: d / |d| = d |d| / |d|^2
      s.radiance = {pl.intensity[0] * inv_d2, pl.intensity[1] * inv_d2, pl.intensity[2] * inv_d2};
      s.pdf = 1.0;
      s.delta = true;
      break;
    }
    case Kind::environment: {
      if (map_) {
        const AliasMap::Pick pk = map_pixels_.sample(u0);
        const int x = static_cast<int>(pk.index) % map_->width, y = static_cast<int>(pk.index) / map_->width;
        s.wi = latlong_direction((x + pk.remapped) / map_->width, (y + u1) / map_->height);
      } else {
        const double z = 1.0 - 2.0 * u0, r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const SinCos phi = turn_sincos(u1);
        s.wi = {r * phi.cos, r * phi.sin, z};
      }
      s.distance = kInf;
      s.radiance = distant_radiance(s.wi);
      s.pdf = distant_pdf(s.wi);
      break;
    }
  }
  s.valid = s.pdf > 0.0 && std::isfinite(s.pdf);
  return s;
}

Rgb Light::distant_radiance(const Vec3& w) const {
  if (kind_ == Kind::sun) return dot(w, sun_dir_) >= cos_half_ ? sun_radiance_ : Rgb{0, 0, 0};
  if (kind_ != Kind::environment) return {0, 0, 0};
  const Rgb& base = std::get<EnvironmentLight>(spec_).radiance;
  if (!map_) return base;
  const double phi = std::atan2(w.y, w.x);
  const double u = (phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi);
  const double v = std::acos(std::clamp(w.z, -1.0, 1.0)) / kPi;
  const int x = std::min(map_->width - 1, static_cast<int>(u * map_->width));
  const int y = std::min(map_->height - 1, static_cast<int>(v * map_->height));
  const float* px = &map_->rgb[3 * (static_cast<size_t>(y) * map_->width + x)];
  return {base[0] * px[0], base[1] * px[1], base[2] * px[2]};
}

double Light::distant_pdf(const Vec3& w) const {
  if (kind_ == Kind::sun) return dot(w, sun_dir_) >= cos_half_ ? sun_pdf_ : 0.0;
  if (kind_ != Kind::environment) return 0.0;
  if (!map_) return 1.0 / (4.0 * kPi);
  if (map_pixels_.empty()) return 0.0;
  const double phi = std::atan2(w.y, w.x);
  const double u = (phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi);
  const double theta = std::acos(std::clamp(w.z, -1.0, 1.0));
  const int x = std::min(map_->width - 1, static_cast<int>(u * map_->width));
  const int y = std::min(map_->height - 1, static_cast<int>(theta / kPi * map_->height));
  // A pixel spans d_phi x d_theta; its solid angle is sin(theta) d_phi d_theta
  // with sin taken at the sampled point (uniform inside the pixel in (phi, theta)).
  const double sin_t = std::sin(theta);
  if (!(sin_t > 0.0)) return 0.0;
  const double pixel_angle = (2 * kPi / map_->width) * (kPi / map_->height) * sin_t;
  return map_pixels_.pmf(static_cast<size_t>(y) * map_->width + x) / pixel_angle;
}

Rgb Light::area_radiance(const Vec3& ng, const Vec3& toward_p) const {
  if (kind_ == Kind::quad) return dot(toward_p, normal_) > 0.0 ? std::get<QuadLight>(spec_).radiance : Rgb{0, 0, 0};
  if (kind_ == Kind::sphere) return dot(toward_p, ng) > 0.0 ? std::get<SphereLight>(spec_).radiance : Rgb{0, 0, 0};
  return {0, 0, 0};
}

double Light::area_pdf(const Vec3& p, const Vec3& q) const {
  if (kind_ == Kind::quad) {
    const Vec3 d = q - p;
    const double d2 = dot(d, d);
    const double cos_l = -dot(d, normal_) / std::sqrt(d2);
    return cos_l > 0.0 ? d2 / (cos_l * area_) : 0.0;
  }
  if (kind_ == Kind::sphere) {
    const SphereLight& sp = std::get<SphereLight>(spec_);
    const double dc = length(sp.center - p);
    if (!(dc > sp.radius)) return 0.0;
    const double sin_max = sp.radius / dc;
    const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin_max * sin_max));
    return 1.0 / (2.0 * kPi * (1.0 - cos_max));
  }
  return 0.0;
}

}  // namespace nefbm
