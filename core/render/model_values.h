#pragma once
// Where a tabulated material's BRDF values come from (`brdf_values:` of a
// scene job, `--values` of `nefbm render`): its tables (the paper's renderer,
// the default), or the model itself, with the tables serving only as the
// sampling density (docs/model.md, section 8).

#include <array>
#include <memory>
#include <string>

#include "model/material.h"
#include "numeric/vec3.h"
#include "render/scene.h"

namespace nefbm {

enum class BrdfValues { table, model };
const char* brdf_values_name(BrdfValues v);
bool parse_brdf_values(const std::string& text, BrdfValues& out);

// The model's own BRDF per RGB channel, rho_c = sum_j C_cj rho(W; lambda_j)
// (spec sections 3 and 4): one eq. 10 evaluation a reference serves all three
// channels. 1/sr, cosine not included; wo toward the viewer, wi toward the light.
class ChannelModel {
 public:
  ChannelModel(std::shared_ptr<const Material> material, const std::array<ReferenceWeights, 3>& channels);

  // texture scales the Lambertian term rho_D only, as it scales a table's
  // diffuse part.
  Rgb eval(const Vec3& wo, const Vec3& wi, const Rgb& texture) const;
  // pi times the Lambertian term per channel, times the texture.
  Rgb diffuse_albedo(const Rgb& texture) const;

 private:
  std::shared_ptr<const Material> material_;
  std::array<ReferenceWeights, 3> channels_;
  std::vector<bool> used_;  // a reference some channel gives weight
  Rgb diffuse_{0, 0, 0};    // sum_j C_cj rho_D,j, 1/sr
};

}  // namespace nefbm
