#pragma once
// What a direction sampler returns: the direction and the density of what was
// actually done to draw it (per unit solid angle, 1/sr; cosine not included).
// valid == false (and pdf 0) means nothing could be drawn.

#include "numeric/vec3.h"

namespace nefbm {

struct SampledDirection {
  Vec3 wi;
  double pdf = 0.0;  // 1/sr
  bool valid = false;
};

}  // namespace nefbm
