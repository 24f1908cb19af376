#include "render_output.h"

#include <map>

#include <gtest/gtest.h>

namespace nefbm {

namespace {

std::map<std::string, std::string> as_map(const std::vector<std::pair<std::string, std::string>>& h) {
  std::map<std::string, std::string> m;
  for (const auto& [k, v] : h) EXPECT_TRUE(m.emplace(k, v).second) << k << " twice";
  return m;
}

ImageProvenance a_render() {
  ImageProvenance p;
  p.scene_file = "/scenes/vases.yaml";
  p.materials = "0221 Red Dirt at 40x40x80";
  p.settings.strategy = Strategy::brdf;
  p.settings.spp = 12;
  p.settings.seed = 99;
  p.settings.max_depth = 3;
  p.counters.samples = 1234;
  p.counters.nonfinite = 2;
  return p;
}

}  // namespace

TEST(ExrHeader, SaysHowTheImageWasMade) {
  ImageProvenance p = a_render();
  p.table = "40x40x80";
  p.seconds = 1.5;
  const auto h = as_map(exr_header(p));
  EXPECT_EQ(h, (std::map<std::string, std::string>{{"nefbm.scene", "/scenes/vases.yaml"},
                                                   {"nefbm.materials", "0221 Red Dirt at 40x40x80"},
                                                   {"nefbm.spp", "12"},
                                                   {"nefbm.seed", "99"},
                                                   {"nefbm.sampling", "brdf"},
                                                   {"nefbm.brdf_values", "table"},
                                                   {"nefbm.sampler", "sobol"},
                                                   {"nefbm.variance", "4 replicates"},
                                                   {"nefbm.max_depth", "3"},
                                                   {"nefbm.table", "40x40x80"},
                                                   {"nefbm.samples", "1234"},
                                                   {"nefbm.nonfinite_rejected", "2"},
                                                   {"nefbm.seconds", "1.500000"}}));
}

TEST(ExrHeader, AJobsImageNamesItsJobAndSaysWhatBiasesIt) {
  ImageProvenance p = a_render();
  p.job = "nightly";
  p.settings.clamp_luminance = 0.25;
  p.target = ErrorTarget{0.02, 512};
  const auto h = as_map(exr_header(p));
  EXPECT_EQ(h.at("nefbm.job"), "nightly");
  EXPECT_EQ(h.at("nefbm.clamp"), "0.25");
  EXPECT_EQ(h.at("nefbm.spp"), "adaptive, at most 512");
  EXPECT_EQ(h.count("nefbm.table"), 0u);    // each material has its own
  EXPECT_EQ(h.count("nefbm.seconds"), 0u);  // a job's images are the same bytes on every run
  p.values = BrdfValues::model;
  EXPECT_EQ(as_map(exr_header(p)).at("nefbm.brdf_values"), "model");
  p.settings.sampler = SamplerKind::independent;
  EXPECT_EQ(as_map(exr_header(p)).at("nefbm.variance"), "samples");
}

TEST(ExrHeader, AnUnclampedRenderOutsideAJobSaysNeither) {
  const auto h = as_map(exr_header(a_render()));
  EXPECT_EQ(h.count("nefbm.job"), 0u);
  EXPECT_EQ(h.count("nefbm.clamp"), 0u);
}

}  // namespace nefbm
