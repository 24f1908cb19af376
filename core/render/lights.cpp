#include "render/lights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "numeric/warp.h"
#include "render/frame.h"
#include "render/spherical_rectangle.h"
#include "util/angle.h"

namespace nefbm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// A rectangular quad light is sampled by solid angle where that solid angle
// (sr) lies inside this range, by area elsewhere: far away the two are alike
// (and the spherical rectangle's angles cancel to few digits), and from nearly
// in its plane the parametrization degenerates. sample() and pdf() decide
// alike from p, so every pdf is the density the sample was drawn with.
bool by_solid_angle(const SphericalRectangle& r) { return r.solid_angle() > 1e-5 && r.solid_angle() < 6.2; }

// Lat-long mapping: +z up; u along azimuth, v from the zenith (row 0) down.
Vec3 latlong_direction(double u, double v) {
  const SinCos phi = turn(u);
  const double theta = kPi * v, sin_t = std::sin(theta);
  return {sin_t * phi.cos, sin_t * phi.sin, std::cos(theta)};
}
}  // namespace

Light::Light(const LightSpec& spec, std::shared_ptr<const Image> env_map) : spec_(spec), map_(std::move(env_map)) {
  if (const auto* q = std::get_if<QuadLight>(&spec)) {
    kind_ = Kind::quad;
    cross_ = cross(q->edge_u, q->edge_v);
    area_ = length(cross_);
    normal_ = (1.0 / area_) * cross_;
    rectangle_ = std::fabs(dot(q->edge_u, q->edge_v)) <= 1e-12 * length(q->edge_u) * length(q->edge_v);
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
      if (!(dot(q.corner - p, normal_) < 0.0)) return s;  // behind the one-sided emitter, or in its plane
      double solid_angle = 0.0;
      Vec3 x = q.corner + u0 * q.edge_u + u1 * q.edge_v;
      if (rectangle_) {
        const SphericalRectangle r(p, q.corner, q.edge_u, q.edge_v);
        if (by_solid_angle(r)) {
          solid_angle = r.solid_angle();
          x = r.point(u0, u1);
        }
      }
      const Vec3 d = x - p;
      s.distance = length(d);
      if (!(s.distance > 0.0)) return s;
      s.wi = (1.0 / s.distance) * d;
      const double cos_l = -dot(s.wi, normal_);
      if (!(cos_l > 0.0)) return s;
      s.radiance = q.radiance;
      s.pdf = solid_angle > 0.0 ? 1.0 / solid_angle : s.distance * s.distance / (cos_l * area_);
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
        const AliasMap::Sample pk = map_pixels_.sample(u0);
        const int x = static_cast<int>(pk.index) % map_->width, y = static_cast<int>(pk.index) / map_->width;
        s.wi = latlong_direction((x + pk.remapped) / map_->width, (y + u1) / map_->height);
      } else {
        s.wi = sample_sphere(u0, u1);
      }
      s.distance = kInf;
      s.radiance = radiance(p, s.wi);
      s.pdf = pdf(p, s.wi);
      break;
    }
  }
  s.valid = s.pdf > 0.0 && std::isfinite(s.pdf);
  return s;
}

Rgb Light::radiance(const Vec3& p, const Vec3& wi) const {
  switch (kind_) {
    case Kind::quad: return dot(wi, normal_) < 0.0 ? std::get<QuadLight>(spec_).radiance : Rgb{0, 0, 0};
    case Kind::sphere: {
      const SphereLight& sp = std::get<SphereLight>(spec_);
      return length(sp.center - p) > sp.radius ? sp.radiance : Rgb{0, 0, 0};  // its outside emits
    }
    case Kind::sun: return dot(wi, sun_dir_) >= cos_half_ ? sun_radiance_ : Rgb{0, 0, 0};
    case Kind::point: return {0, 0, 0};
    case Kind::environment: break;
  }
  const Rgb& base = std::get<EnvironmentLight>(spec_).radiance;
  if (!map_) return base;
  const Pixel px = map_pixel(wi);
  const float* v = &map_->rgb[3 * (static_cast<size_t>(px.y) * map_->width + px.x)];
  return {base[0] * v[0], base[1] * v[1], base[2] * v[2]};
}

double Light::pdf(const Vec3& p, const Vec3& wi) const {
  switch (kind_) {
    case Kind::quad: {
      // Where the ray p + t wi meets the quad's plane, and whether inside it:
      // q - corner = a edge_u + b edge_v with a and b in [0, 1].
      const QuadLight& q = std::get<QuadLight>(spec_);
      const double cos_l = -dot(wi, normal_);
      if (!(cos_l > 0.0)) return 0.0;
      const double t = dot(p - q.corner, normal_) / cos_l;
      if (!(t > 0.0)) return 0.0;
      const Vec3 d = p + t * wi - q.corner;
      const double n2 = area_ * area_;
      const double a = dot(cross(d, q.edge_v), cross_) / n2, b = dot(cross(q.edge_u, d), cross_) / n2;
      if (!(a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0)) return 0.0;
      if (rectangle_) {
        const SphericalRectangle r(p, q.corner, q.edge_u, q.edge_v);
        if (by_solid_angle(r)) return 1.0 / r.solid_angle();
      }
      return t * t / (cos_l * area_);
    }
    case Kind::sphere: {
      const SphereLight& sp = std::get<SphereLight>(spec_);
      const Vec3 to_c = sp.center - p;
      const double dc = length(to_c);
      if (!(dc > sp.radius)) return 0.0;
      const double sin_max = sp.radius / dc;
      const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin_max * sin_max));
      if (dot(wi, to_c) < cos_max * dc) return 0.0;
      return 1.0 / (2.0 * kPi * (1.0 - cos_max));
    }
    case Kind::sun: return dot(wi, sun_dir_) >= cos_half_ ? sun_pdf_ : 0.0;
    case Kind::point: return 0.0;
    case Kind::environment: break;
  }
  if (!map_) return 1.0 / (4.0 * kPi);
  if (map_pixels_.empty()) return 0.0;
  // A pixel spans d_phi x d_theta; its solid angle is sin(theta) d_phi d_theta
  // with sin taken at wi (samples are uniform inside the pixel in (phi, theta)).
  const Pixel px = map_pixel(wi);
  const double sin_t = std::sin(px.theta);
  if (!(sin_t > 0.0)) return 0.0;
  const double pixel_angle = (2 * kPi / map_->width) * (kPi / map_->height) * sin_t;
  return map_pixels_.pmf(static_cast<size_t>(px.y) * map_->width + px.x) / pixel_angle;
}

Light::Pixel Light::map_pixel(const Vec3& w) const {
  const double phi = std::atan2(w.y, w.x);
  const double u = (phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi);
  const double theta = std::acos(std::clamp(w.z, -1.0, 1.0));
  return {std::min(map_->width - 1, static_cast<int>(u * map_->width)),
          std::min(map_->height - 1, static_cast<int>(theta / kPi * map_->height)), theta};
}

}  // namespace nefbm
