#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "numeric/warp.h"

namespace nefbm {

Camera::Camera(const CameraSpec& spec, const ImageSpec& image)
    : origin_(spec.position),
      half_extent_(std::tan(0.5 * spec.fov_deg * kRadPerDeg)),
      inv_larger_(2.0 / std::max(image.width, image.height)),
      aperture_(spec.aperture),
      width_(image.width),
      height_(image.height) {
  const Vec3 view = spec.look_at - spec.position;
  forward_ = normalize(view);
  right_ = normalize(cross(forward_, spec.up));
  up_ = cross(right_, forward_);
  focus_ = spec.focus > 0.0 ? spec.focus : length(view);
}

CameraRay Camera::ray(int x, int y, double jx, double jy, double u0, double u1) const {
  // Image-plane coordinates at unit distance, square pixels, centred.
  const double px = ((x + jx) - 0.5 * width_) * inv_larger_ * half_extent_;
  const double py = (0.5 * height_ - (y + jy)) * inv_larger_ * half_extent_;
  const Vec3 d = forward_ + px * right_ + py * up_;
  if (aperture_ <= 0.0) return {origin_, normalize(d)};
  // Thin lens: the ray through the lens point that meets the pinhole ray at the focus distance.
  const double r = aperture_ * std::sqrt(u0);
  const SinCos phi = turn(u1);
  const Vec3 lens = origin_ + (r * phi.cos) * right_ + (r * phi.sin) * up_;
  const Vec3 focus_point = origin_ + focus_ * d;
  return {lens, normalize(focus_point - lens)};
}

}  // namespace nefbm
