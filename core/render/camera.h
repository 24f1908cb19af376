#pragma once
// A thin-lens camera (a pinhole when the aperture is 0). fov is the full
// angle across the image's larger dimension.

#include "render/scene.h"

namespace nefbm {

struct CameraRay {
  Vec3 origin, direction;  // direction normalized
};

class Camera {
 public:
  Camera(const CameraSpec& spec, const ImageSpec& image);

  // Pixel (x, y) with y = 0 at the top, offsets jx, jy in [0, 1) inside the
  // pixel, lens sample (u0, u1) in [0, 1)^2.
  CameraRay ray(int x, int y, double jx, double jy, double u0, double u1) const;
  // False for a pinhole, whose rays do not read the lens sample.
  bool has_lens() const { return aperture_ > 0.0; }

 private:
  Vec3 origin_, forward_, right_, up_;
  double half_extent_;  // tan(fov / 2)
  double inv_larger_;   // 2 / larger dimension
  double aperture_, focus_;
  int width_, height_;
};

}  // namespace nefbm
