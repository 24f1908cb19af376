#pragma once
// The three terms of eq. 10, kept apart so every caller can report them.
// As BRDF values they are in 1/sr; as directional albedos, dimensionless.

#include "numeric/denormal.h"

namespace nefbm {

struct BrdfTerms {
  double first_surface = 0.0;
  double diffuse = 0.0;
  double volumetric = 0.0;

  double total() const { return first_surface + diffuse + volumetric; }

  BrdfTerms& add_scaled(const BrdfTerms& o, double c) {
    first_surface += c * o.first_surface;
    diffuse += c * o.diffuse;
    volumetric += c * o.volumetric;
    return *this;
  }

  // Each term 0 or a normal double (numeric/denormal.h).
  BrdfTerms& flush_denormals() {
    first_surface = flush_denormal(first_surface);
    diffuse = flush_denormal(diffuse);
    volumetric = flush_denormal(volumetric);
    return *this;
  }
};

}  // namespace nefbm
