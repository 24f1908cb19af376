#pragma once
// What a surface is made of, behind the one sampling interface the integrator
// uses for every material and strategy. All in the local shading frame (+z
// the shading normal): wo toward the viewer (the tables' receiver wr), wi
// toward the light. BRDF values f are in 1/sr with the cosine not included;
// pdf is per unit solid angle of wi (1/sr); a sample with valid == false
// carries nothing. texture: a per-channel factor on the diffuse part (1 is
// untextured).

#include <array>
#include <memory>

#include "render/model_values.h"
#include "render/scene.h"
#include "sampling/split_sampler.h"

namespace nefbm {

struct SurfaceSample {
  Vec3 wi;
  Rgb f{0, 0, 0};    // the BRDF at (wo, wi), 1/sr
  double pdf = 0.0;  // 1/sr
  bool valid = false;
};

class SurfaceMaterial {
 public:
  virtual ~SurfaceMaterial() = default;

  virtual Rgb eval(const Vec3& wo, const Vec3& wi, const Rgb& texture) const = 0;
  // The density sample() draws wi with.
  virtual double pdf(const Vec3& wo, const Vec3& wi) const = 0;
  // u: four numbers uniform on [0, 1), read as two 2D pairs (u[0], u[1]) and
  // (u[2], u[3]) that a Sobol sampler stratifies each (sampling/path_sampler.h).
  // A discrete choice (the tabulated material's channel, then its branch, row
  // and sign of dphi) is read from u[0] and passes on what is left of it,
  // uniform again, rather than taking dimensions of its own: the choices and
  // the alias map's cell (u[1]) share the first pair, a direction inside the
  // cell or the cosine's direction the second (u[0], u[1] for CosineSampled).
  virtual SurfaceSample sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& texture) const = 0;
  // How many of those pairs sample() reads: 1 (u[0], u[1] only) or 2. The
  // integrator draws only these, so a cosine-sampled vertex costs the
  // sampler one pair rather than two.
  virtual int sample_pairs() const = 0;
  // False when built without importance sampling data (strategies light and
  // cosine need none): such a material is sampled through CosineSampled.
  virtual bool has_sampler() const = 0;
  // The diffuse albedo seen from wo (pi rho_d per channel), for the albedo layer.
  virtual Rgb diffuse_albedo(const Vec3& wo, const Rgb& texture) const = 0;
};

// Another material's BRDF, sampled by the cosine: the cosine strategy, and
// any material without a sampler of its own.
class CosineSampled final : public SurfaceMaterial {
 public:
  explicit CosineSampled(const SurfaceMaterial& base) : base_(base) {}
  Rgb eval(const Vec3& wo, const Vec3& wi, const Rgb& texture) const override { return base_.eval(wo, wi, texture); }
  double pdf(const Vec3& wo, const Vec3& wi) const override;
  SurfaceSample sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& texture) const override;
  int sample_pairs() const override { return 1; }
  bool has_sampler() const override { return true; }
  Rgb diffuse_albedo(const Vec3& wo, const Rgb& texture) const override { return base_.diffuse_albedo(wo, texture); }

 private:
  const SurfaceMaterial& base_;
};

class LambertMaterial final : public SurfaceMaterial {
 public:
  explicit LambertMaterial(const Rgb& albedo)
      : albedo_(albedo), brdf_{albedo[0] / kPi, albedo[1] / kPi, albedo[2] / kPi} {}
  Rgb eval(const Vec3& wo, const Vec3& wi, const Rgb& texture) const override;
  double pdf(const Vec3& wo, const Vec3& wi) const override;
  SurfaceSample sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& texture) const override;
  int sample_pairs() const override { return 1; }
  bool has_sampler() const override { return true; }
  Rgb diffuse_albedo(const Vec3&, const Rgb& texture) const override;

 private:
  Rgb albedo_;
  Rgb brdf_;  // albedo / pi, 1/sr
};

// A tabulated NEF material: one table per RGB channel (resolutions may
// differ). Its sampler is the paper's split per channel (cosine for rho_d,
// alias maps for the residual), the three channels mixed with weight 1/3, so
// the pdf is exact whichever channel drew the sample.
//
// With a ChannelModel (brdf_values: model) eval() returns the model's own
// values and the tables serve only as the density, mixed with a cosine share
// of kModelCosineShare so that it is positive wherever the model is (a table
// cell flushed to 0, a lobe between cell centres): unbiased for the model
// whatever the resolution, which then sets only the noise.
class TabulatedMaterial final : public SurfaceMaterial {
 public:
  struct Channel {
    std::shared_ptr<const BrdfTable> table;
    std::shared_ptr<const TableSampler> sampler;  // may be null (no alias maps)
  };
  static constexpr double kModelCosineShare = 0.05;
  explicit TabulatedMaterial(std::array<Channel, 3> channels, std::shared_ptr<const ChannelModel> model = nullptr);

  Rgb eval(const Vec3& wo, const Vec3& wi, const Rgb& texture) const override;
  double pdf(const Vec3& wo, const Vec3& wi) const override;
  SurfaceSample sample(const Vec3& wo, const std::array<double, 4>& u, const Rgb& texture) const override;
  int sample_pairs() const override { return 2; }
  bool has_sampler() const override { return has_sampler_; }
  Rgb diffuse_albedo(const Vec3& wo, const Rgb& texture) const override;

 private:
  Rgb eval(const PairAngles& angles, const Rgb& texture) const;
  // The three channels' split samplers mixed 1/3 each, at wo's orientation.
  double table_pdf(const TableSampler::Orientation& o, const TableSampler::Incident& in) const;

  std::array<Channel, 3> channels_;
  std::shared_ptr<const ChannelModel> model_;  // null: values from the tables
  std::array<std::unique_ptr<SplitSampler>, 3> split_;
  bool has_sampler_;
};

}  // namespace nefbm
