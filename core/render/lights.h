#pragma once
// Lights for next-event estimation and for the MIS weights of rays that hit
// them. Densities are per unit solid angle at the shaded point; a delta light
// (point) has no density and is reached only by next-event estimation.

#include <array>
#include <memory>
#include <vector>

#include "image/image.h"
#include "render/scene.h"
#include "sampling/alias_map.h"

namespace nefbm {

struct LightSample {
  Vec3 wi;                 // unit, toward the light
  double distance = 0.0;   // to the sampled point; +inf for distant lights
  Rgb radiance{0, 0, 0};   // arriving along -wi (for a point light: I / d^2)
  double pdf = 0.0;        // solid angle density; 1 for a delta light
  bool delta = false;
  bool valid = false;
};

class Light {
 public:
  // env_map: the lat-long image for an environment light with a map, or null.
  Light(const LightSpec& spec, std::shared_ptr<const Image> env_map);

  // A direction toward the light from p, from two uniform numbers.
  LightSample sample(const Vec3& p, double u0, double u1) const;
  // The density sample() has for direction wi (unit) from p, 1/sr: 0 for a
  // direction that misses the light, and for a point light (a delta).
  double pdf(const Vec3& p, const Vec3& wi) const;
  // The radiance arriving at p along -wi from this light, for a wi that
  // reaches it (W / (sr m^2)): 0 from the back of a one-sided emitter.
  Rgb radiance(const Vec3& p, const Vec3& wi) const;

  // A point light: a delta, whose sample() reads neither number.
  bool is_delta() const { return kind_ == Kind::point; }
  // Environment and sun: reached by rays that leave the scene.
  bool is_distant() const { return kind_ == Kind::environment || kind_ == Kind::sun; }

  const LightSpec& spec() const { return spec_; }

 private:
  enum class Kind { environment, quad, sphere, sun, point };
  Kind kind_;
  LightSpec spec_;
  // Quad: unit normal (the emitting side), cross(edge_u, edge_v) and its area;
  // a rectangle (edges perpendicular) is sampled by solid angle
  // (render/spherical_rectangle.h), a parallelogram by area.
  Vec3 normal_, cross_;
  double area_ = 0.0;
  bool rectangle_ = false;
  // Sun: toward it, the cosine of its angular radius, the density of its cone (1/sr), its radiance.
  Vec3 sun_dir_;
  double cos_half_ = 1.0, sun_pdf_ = 0.0;
  Rgb sun_radiance_{0, 0, 0};
  // The environment map's pixel that direction w falls in, and w's polar angle (rad).
  struct Pixel {
    int x, y;
    double theta;
  };
  Pixel map_pixel(const Vec3& w) const;
  // Environment map: one alias map over pixels, weight luminance x sin(theta).
  std::shared_ptr<const Image> map_;
  AliasMap map_pixels_;
};

}  // namespace nefbm
