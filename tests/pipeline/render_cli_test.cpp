// nefbm render through the real binary: outputs, determinism, refusals.

#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "render_output.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using json = nlohmann::json;
using test::run_nefbm;

namespace {
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("render_cli") {}
};

const std::string kFurnace = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/furnace.yaml";

std::string render(const TempDir& d, const std::string& out, const std::string& extra) {
  const auto r = run_nefbm("--results " + d.path + " render " + kFurnace + " --spp 4 --json --out " + d.path + "/" + out +
                           " " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.out;
}
}  // namespace

TEST(RenderCli, WritesLayersMetadataAndPreview) {
  TempDir d;
  const json j = json::parse(render(d, "a.exr", "--sampling mis"));
  for (const char* k : {"seconds", "samples", "extension_rays", "shadow_rays", "samples_per_s", "rays_per_s",
                        "nonfinite_rejected", "saturated_values"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["saturated_values"].get<int>(), 0);
  EXPECT_EQ(j["samples"].get<long>(), 64L * 64 * 4);
  EXPECT_TRUE(std::filesystem::exists(d.path + "/a.png"));
  Imf::InputFile in((d.path + "/a.exr").c_str());
  const Imf::ChannelList& ch = in.header().channels();
  for (const char* c : {"R", "G", "B", "variance.R", "albedo.G", "normal.B", "depth.Y", "count.Y"})
    EXPECT_NE(ch.findChannel(c), nullptr) << c;
  EXPECT_EQ(read_exr_attribute(d.path + "/a.exr", "nefbm.spp"), "4");
  EXPECT_EQ(read_exr_attribute(d.path + "/a.exr", "nefbm.sampling"), "mis");
  EXPECT_EQ(read_exr_attribute(d.path + "/a.exr", "nefbm.sampler"), "sobol");  // the default
  EXPECT_EQ(j["sampler"], "sobol");
  EXPECT_NE(read_exr_attribute(d.path + "/a.exr", "nefbm.materials").find("0221"), std::string::npos);
  // As a job's image: the scene absolute, and the samples traced.
  EXPECT_EQ(read_exr_attribute(d.path + "/a.exr", "nefbm.scene"), std::filesystem::path(kFurnace).lexically_normal().string());
  EXPECT_EQ(read_exr_attribute(d.path + "/a.exr", "nefbm.samples"), std::to_string(64 * 64 * 4));
}

// --values model: the model's own BRDF values, said in the JSON and the EXR
// header (table, the default, too); another image from the same samples.
TEST(RenderCli, ModelValuesAreRecorded) {
  TempDir d;
  const json table = json::parse(render(d, "t.exr", ""));
  const json model = json::parse(render(d, "m.exr", "--values model"));
  EXPECT_EQ(table["brdf_values"], "table");
  EXPECT_EQ(model["brdf_values"], "model");
  EXPECT_EQ(read_exr_attribute(d.path + "/t.exr", "nefbm.brdf_values"), "table");
  EXPECT_EQ(read_exr_attribute(d.path + "/m.exr", "nefbm.brdf_values"), "model");
  EXPECT_NE(read_exr_rgb(d.path + "/t.exr").rgb, read_exr_rgb(d.path + "/m.exr").rgb);
  const auto bad = run_nefbm("render " + kFurnace + " --spp 1 --values Model --out " + d.path + "/x.exr");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--values: one of table, model; got 'Model'"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(d.path + "/x.exr"));
}

TEST(RenderCli, ThreadsAndTilesDoNotChangeABit) {
  TempDir d;
  render(d, "t1.exr", "--threads 1 --tile 16");
  render(d, "t2.exr", "--threads 2 --tile 64");
  render(d, "t3.exr", "--threads 2 --tile 5");
  const Image a = read_exr_rgb(d.path + "/t1.exr"), b = read_exr_rgb(d.path + "/t2.exr"), c = read_exr_rgb(d.path + "/t3.exr");
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
  // An upper-case .EXR is an EXR file too (it was refused), the same image.
  render(d, "T4.EXR", "--threads 2 --tile 16");
  EXPECT_EQ(a.rgb, read_exr_rgb(d.path + "/T4.EXR").rgb);
  EXPECT_TRUE(std::filesystem::exists(d.path + "/T4.png"));
  // A different seed is a different image.
  render(d, "s2.exr", "--seed 2");
  EXPECT_NE(a.rgb, read_exr_rgb(d.path + "/s2.exr").rgb);
  // The independent sampler: its own image, the same on any threads and tiles.
  const json i1 = json::parse(render(d, "i1.exr", "--sampler independent --threads 1 --tile 16"));
  render(d, "i2.exr", "--sampler independent --threads 2 --tile 5");
  EXPECT_EQ(i1["sampler"], "independent");
  EXPECT_EQ(read_exr_attribute(d.path + "/i1.exr", "nefbm.sampler"), "independent");
  const Image i = read_exr_rgb(d.path + "/i1.exr");
  EXPECT_EQ(i.rgb, read_exr_rgb(d.path + "/i2.exr").rgb);
  EXPECT_NE(a.rgb, i.rgb);
  // Sobol with the samples' variance: one sequence a pixel, its own image.
  EXPECT_EQ(json::parse(render(d, "r.exr", ""))["error_replicates"], 4);
  EXPECT_EQ(read_exr_attribute(d.path + "/r.exr", "nefbm.variance"), "4 replicates");
  const json v = json::parse(render(d, "v.exr", "--variance samples"));
  EXPECT_EQ(v["error_replicates"], 1);
  EXPECT_EQ(read_exr_attribute(d.path + "/v.exr", "nefbm.variance"), "samples");
  EXPECT_NE(a.rgb, read_exr_rgb(d.path + "/v.exr").rgb);
}

TEST(RenderCli, BadScenesAndOptionsAreExitTwo) {
  TempDir d;
  const std::string bad = d.path + "/bad.yaml";
  std::ofstream(bad) << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                        "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1, materail: \"0221\"}\n";
  const auto r = run_nefbm("render " + bad + " --spp 1 --out " + d.path + "/x.exr");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":4:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d.path + "/x.exr"));
  EXPECT_EQ(run_nefbm("render " + kFurnace + " --spp 1 --sampling fancy --out " + d.path + "/x.exr").status, 2);
  const auto sampler = run_nefbm("render " + kFurnace + " --spp 1 --sampler halton --out " + d.path + "/x.exr");
  EXPECT_EQ(sampler.status, 2);
  EXPECT_NE(sampler.err.find("--sampler: one of sobol, independent; got 'halton'"), std::string::npos) << sampler.err;
  EXPECT_EQ(run_nefbm("render " + kFurnace + " --spp 0 --out " + d.path + "/x.exr").status, 2);
  const auto variance = run_nefbm("render " + kFurnace + " --spp 1 --variance replicate --out " + d.path + "/x.exr");
  EXPECT_EQ(variance.status, 2);
  EXPECT_NE(variance.err.find("--variance: one of replicates, samples; got 'replicate'"), std::string::npos) << variance.err;
  const auto independent =
      run_nefbm("render " + kFurnace + " --spp 1 --sampler independent --variance replicates --out " + d.path + "/x.exr");
  EXPECT_EQ(independent.status, 2);
  EXPECT_NE(independent.err.find("--variance: replicates are for --sampler sobol"), std::string::npos) << independent.err;
  // The job spec's limits: 2^24 spp, tiles of 4096 pixels.
  EXPECT_EQ(run_nefbm("render " + kFurnace + " --spp 16777217 --out " + d.path + "/x.exr").status, 2);
  EXPECT_EQ(run_nefbm("render " + kFurnace + " --spp 1 --tile 4097 --out " + d.path + "/x.exr").status, 2);
  EXPECT_EQ(run_nefbm("render " + kFurnace + " --spp 1 --out " + d.path + "/x.png").status, 2);
  std::ofstream(bad) << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                        "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1, material: \"4242\"}\n";
  const auto unknown = run_nefbm("--results " + d.path + " render " + bad + " --spp 1 --out " + d.path + "/x.exr");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find(bad + ":4:60: objects[0].material: no material with id \"4242\""), std::string::npos)
      << unknown.err;
  // A bad mesh: at its line, with the scene line that names it, before any table is built.
  std::ofstream(d.path + "/bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  std::ofstream(bad) << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                        "objects:\n  - {type: mesh, file: bad.obj, material: \"0221\"}\n";
  const auto mesh = run_nefbm("--results " + d.path + " render " + bad + " --spp 1 --out " + d.path + "/x.exr");
  EXPECT_EQ(mesh.status, 2);
  EXPECT_NE(mesh.err.find(d.path + "/bad.obj:3:7: f: vertex 3 does not exist: the file has 2 vertices; the file is named at " +
                          bad + ":4:24 (objects[0].file)"),
            std::string::npos)
      << mesh.err;
  EXPECT_FALSE(std::filesystem::exists(d.path + "/cache"));
  // Where no file can be written: refused before the render, not at its last rename.
  std::filesystem::create_directories(d.path + "/folder.exr");
  const auto into_folder = run_nefbm("--results " + d.path + " render " + kFurnace + " --spp 1 --out " + d.path + "/folder.exr");
  EXPECT_EQ(into_folder.status, 2);
  EXPECT_NE(into_folder.err.find("--out: " + d.path + "/folder.exr is a folder"), std::string::npos) << into_folder.err;
  std::ofstream(d.path + "/file") << "x";
  const auto under_file = run_nefbm("--results " + d.path + " render " + kFurnace + " --spp 1 --out " + d.path + "/file/x.exr");
  EXPECT_EQ(under_file.status, 2);
  EXPECT_NE(under_file.err.find(d.path + "/file is not a folder"), std::string::npos) << under_file.err;
  const auto results_file = run_nefbm("--results " + d.path + "/file render " + kFurnace + " --spp 1 --out " + d.path + "/file/x.exr");
  EXPECT_EQ(results_file.status, 2);
  EXPECT_NE(results_file.err.find("--results: " + d.path + "/file is not a folder"), std::string::npos) << results_file.err;
  const auto table_into_folder =
      run_nefbm("--results " + d.path + " tabulate --material 0221 --channel G --resolution 4x4x8 --out " + d.path + "/folder.exr");
  EXPECT_EQ(table_into_folder.status, 2) << table_into_folder.err;
}

// An environment map is radiance: a NaN, negative or huge pixel is refused
// naming the map and the pixel, before the render.
TEST(RenderCli, AnEnvironmentMapOutsideItsRangeIsRefusedAtItsPixel) {
  TempDir d;
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), -1.0f, 1e20f}) {
    std::vector<float> px(3 * 4 * 2, 0.5f);
    px[3 * 5 + 1] = bad;  // pixel (1, 1), G
    write_exr(d.path + "/sky.exr", 4, 2, {{"", 3, px}}, {});
    std::ofstream(d.path + "/sky.yaml") << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                           "lights:\n  - {type: environment, radiance: [1, 1, 1], map: sky.exr}\n"
                                           "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}\n";
    const auto r = run_nefbm("--results " + d.path + " render " + d.path + "/sky.yaml --spp 1 --out " + d.path + "/sky-out.exr");
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find(d.path + "/sky.exr: file: pixel (1, 1) channel G is "), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(d.path + "/sky-out.exr"));
  }
}

// A film value beyond float range is written as +-FLT_MAX, never Inf, and
// counted in the EXR's metadata.
TEST(RenderOutput, ValuesBeyondFloatRangeAreSaturatedAndCounted) {
  TempDir d;
  Film film(2, 1);
  film.at(0, 0).add({1e300, 1.0, 2.0});
  film.at(0, 0).add({1e300, 1.0, 2.0});
  film.at(1, 0).add({0.5, 0.5, 0.5});
  EXPECT_EQ(write_render_outputs(d.path + "/x.exr", d.path + "/x.png", film, {}), 1u);  // the mean's R; variance 0
  EXPECT_EQ(read_exr_attribute(d.path + "/x.exr", "nefbm.saturated_values"), "1");
  film.at(0, 0).add({-1e300, 1.0, 2.0});
  EXPECT_EQ(write_render_outputs(d.path + "/x.exr", d.path + "/x.png", film, {}), 2u);  // and its variance
  EXPECT_EQ(read_exr_attribute(d.path + "/x.exr", "nefbm.saturated_values"), "2");
  const Image img = read_exr_rgb(d.path + "/x.exr");
  EXPECT_EQ(img.rgb[0], std::numeric_limits<float>::max());
  for (const float v : img.rgb) EXPECT_TRUE(std::isfinite(v));
}

TEST(RenderCli, LightAndCosineBuildNoAliasMaps) {
  TempDir d;
  run_nefbm("--results " + d.path + " render " + kFurnace + " --spp 1 --sampling light --out " + d.path + "/l.exr");
  EXPECT_TRUE(std::filesystem::exists(d.path + "/cache/table"));
  EXPECT_FALSE(std::filesystem::exists(d.path + "/cache/alias"));
  run_nefbm("--results " + d.path + " render " + kFurnace + " --spp 1 --sampling brdf --out " + d.path + "/b.exr");
  EXPECT_TRUE(std::filesystem::exists(d.path + "/cache/alias"));
}

// A point light is reached by next-event estimation only: brdf and cosine
// renders of it are said to lack its light, by render and by a job's checks.
TEST(RenderCli, PointLightsUnderBrdfOrCosineSamplingAreWarnedOf) {
  TempDir d;
  const std::string cornell = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/cornell.yaml";
  for (const char* st : {"mis", "light", "brdf", "cosine"}) {
    const auto r = run_nefbm("--results " + d.path + " render " + cornell + " --spp 1 --sampling " + st + " --out " +
                             d.path + "/" + st + ".exr");
    ASSERT_EQ(r.status, 0) << r.err;
    const bool warned = r.err.find("warning: cornell: 1 point light, which " + std::string(st) +
                                   " sampling never reaches") != std::string::npos;
    EXPECT_EQ(warned, std::string(st) == "brdf" || std::string(st) == "cosine") << st << ": " << r.err;
  }
  const std::string job = d.path + "/job.yaml";
  std::ofstream(job) << "job: p\nscenes:\n  - scene: " << cornell << "\n    spp: 1\n    sampling: brdf\n";
  const auto v = run_nefbm("validate " + job);
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.err.find("warning: cornell: 1 point light, which brdf sampling never reaches"), std::string::npos) << v.err;
  // A convergence report's own renders, each strategy once.
  std::ofstream(job) << "job: p\nscenes:\n  - scene: " << cornell << "\n    spp: 1\n"
                     << "reports: [{kind: convergence, strategies: [mis, cosine], max_spp: 2}]\n";
  const auto c = run_nefbm("validate " + job);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.err.find("warning: cornell (convergence report): 1 point light, which cosine sampling never reaches"),
            std::string::npos) << c.err;
  EXPECT_EQ(c.err.find("mis sampling never"), std::string::npos) << c.err;
}

// Objects of one material share its tables: the memory estimate counts
// materials, not objects (200 spheres of Red Dirt were estimated at 200 x 3 tables).
TEST(RenderCli, TheMemoryEstimateCountsEachMaterialsTablesOnce) {
  TempDir d;
  std::string objects;
  for (int i = 0; i < 200; ++i)
    objects += "  - {type: sphere, center: [" + std::to_string(i) + ", 0, 0], radius: 0.4, material: \"0221\"}\n";
  const std::string scene = d.path + "/many.yaml";
  std::ofstream(scene) << "camera: {position: [0, -40, 10], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                          "lights: [{type: environment, radiance: [1, 1, 1]}]\nobjects:\n" << objects;
  // 12x12x24: about 0.3 MB for the three tables and their alias maps, 60 MB
  // counted per object; 64x64x128: about 40 MB, over the cap for one material.
  const std::string render = "NEFBM_MAX_MEMORY_GB=0.02 " + std::string(NEFBM_BIN) + " --results " + d.path + " render " +
                             scene + " --spp 1 --out " + d.path + "/m.exr --table ";
  EXPECT_EQ(std::system((render + "12x12x24 >/dev/null 2>&1").c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(d.path + "/m.exr"));
  const int raw = std::system((render + "64x64x128 >/dev/null 2>&1").c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2);
}

}  // namespace nefbm
