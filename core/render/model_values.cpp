#include "render/model_values.h"

#include <stdexcept>

#include "numeric/denormal.h"
#include "numeric/warp.h"

namespace nefbm {

const char* brdf_values_name(BrdfValues v) { return v == BrdfValues::model ? "model" : "table"; }

bool parse_brdf_values(const std::string& text, BrdfValues& out) {
  for (BrdfValues v : {BrdfValues::table, BrdfValues::model})
    if (text == brdf_values_name(v)) {
      out = v;
      return true;
    }
  return false;
}

ChannelModel::ChannelModel(std::shared_ptr<const Material> material, const std::array<ReferenceWeights, 3>& channels)
    : material_(std::move(material)), channels_(channels) {
  const size_t refs = material_->references().size();
  used_.assign(refs, false);
  for (int c = 0; c < 3; ++c) {
    if (channels_[c].c.size() != refs) throw std::invalid_argument("channel weights do not match the material's references");
    for (size_t j = 0; j < refs; ++j) {
      used_[j] = used_[j] || channels_[c].c[j] != 0.0;
      diffuse_[c] += channels_[c].c[j] * material_->references()[j].params().rho_d;
    }
  }
}

Rgb ChannelModel::eval(const Vec3& wo, const Vec3& wi, const Rgb& t) const {
  Rgb f{0, 0, 0};
  if (!(wo.z > 0.0) || !(wi.z > 0.0)) return f;
  const BrdfGeometry g = BrdfGeometry::from_directions(wi, wo);
  const std::vector<Reference>& refs = material_->references();
  for (size_t j = 0; j < refs.size(); ++j) {
    if (!used_[j]) continue;
    const BrdfTerms r = refs[j].eval(g);
    for (int c = 0; c < 3; ++c)
      f[c] += channels_[c].c[j] * (r.first_surface + r.volumetric + t[c] * r.diffuse);
  }
  for (double& v : f) v = flush_denormal(v);
  return f;
}

Rgb ChannelModel::diffuse_albedo(const Rgb& t) const {
  return {kPi * t[0] * diffuse_[0], kPi * t[1] * diffuse_[1], kPi * t[2] * diffuse_[2]};
}

}  // namespace nefbm
