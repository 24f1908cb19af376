// `nefbm compare` on real runs of a tiny job: noise alone, a material 2%
// brighter, a renderer setting changed, a reproducibility failure, and the
// folders that are not finished runs.

#include "run_compare.h"

#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kRoot = NEFBM_SOURCE_DIR;

// Red Dirt on a grey floor under a sky (a floor, so that path depth matters),
// and a grey sphere alone.
struct TinyJob : test::SpecDir {
  TinyJob() : test::SpecDir("run_compare") {
    fs::copy_file(kRoot + "/configs/materials/0221-red-dirt.yaml", path + "/dirt.yaml");
    write("ball.yaml",
          "camera: {position: [0, -4, 1], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 40}\n"
          "image: {width: 48, height: 48}\nlights: [{type: environment, radiance: [1, 1, 1]}]\n"
          "objects:\n  - {type: sphere, center: [0, 0, 0], radius: 1, material: {file: dirt.yaml}}\n"
          "  - {type: quad, corner: [-4, -4, -1], edge_u: [8, 0, 0], edge_v: [0, 8, 0], material: {lambert: [0.5, 0.5, 0.5]}}\n");
    write("grey.yaml",
          "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 16, height: 16}\n"
          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  }
  // Runs the job with this seed and the ball's max_depth as run `id`;
  // `extra`: more of the job spec.
  test::CommandResult try_run(const std::string& id, int seed, int max_depth = 5, const std::string& extra = "") const {
    write("job.yaml", "job: tiny\nseed: " + std::to_string(seed) +
                          "\nscenes:\n  - scene: ball.yaml\n    spp: 64\n    tile: 16\n    max_depth: " +
                          std::to_string(max_depth) + "\n  - scene: grey.yaml\n    spp: 16\n    tile: 8\n" + extra);
    return test::run_shell("cd " + path + " && " + NEFBM_BIN + " run job.yaml --results res --run-id " + id);
  }
  void run(const std::string& id, int seed, int max_depth = 5, const std::string& extra = "") const {
    const auto r = try_run(id, seed, max_depth, extra);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  // The material's DHR spectrum scaled by `factor` (eq. 11 renormalises rho_d to it).
  void scale_dhr(double factor) const {
    std::ifstream in(path + "/dirt.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {}), out;
    static const std::regex point(R"(  - \[([0-9.]+), ([0-9.]+)\])");
    std::smatch m;
    while (std::regex_search(text, m, point)) {
      out += m.prefix().str() + "  - [" + m[1].str() + ", " + std::to_string(std::stod(m[2].str()) * factor) + "]";
      text = m.suffix().str();
    }
    write("dirt.yaml", out + text);
  }
  std::string run_dir(const std::string& id) const { return path + "/res/tiny/" + id; }
  json compare(const std::string& a, const std::string& b, int expect_status, const std::string& extra = "") const {
    const auto r = test::run_nefbm("compare " + run_dir(a) + " " + run_dir(b) + " --json --fail-on-change" + extra);
    EXPECT_EQ(r.status, expect_status) << r.err << r.out;
    return json::parse(r.out);
  }
};

json image(const json& c, const std::string& scene) {
  for (const json& i : c["images"])
    if (i["scene"] == scene) return i;
  ADD_FAILURE() << "no image " << scene;
  return json::object();
}

bool lists_input(const json& c, const std::string& kind, const std::string& name) {
  for (const json& i : c["inputs"])
    if (i["kind"] == kind && i["name"] == name) return true;
  return false;
}

}  // namespace

TEST(RunCompare, NoiseIsNoChangeAMaterialAndADepthChangeAre) {
  TinyJob j;
  j.run("a", 7);
  j.run("same", 7);
  j.run("seed", 8);
  const json same = j.compare("a", "same", 0);
  EXPECT_FALSE(same["changed"]);
  EXPECT_TRUE(same["same_build"]);
  EXPECT_TRUE(same["inputs"].empty()) << same["inputs"];
  EXPECT_TRUE(same["materials"].empty()) << same["materials"];
  EXPECT_TRUE(image(same, "ball")["identical"]);
  // The manifest holds each render's settings as its image's header says them.
  const json m = json::parse(test::read_bytes(j.run_dir("a") + "/manifest.json"));
  ASSERT_EQ(m["renders"].size(), 2u);
  EXPECT_EQ(m["renders"][0]["settings"]["seed"], "7");
  EXPECT_EQ(m["renders"][0]["settings"]["spp"], "64");
  EXPECT_FALSE(m["renders"][0]["settings"].contains("samples"));
  EXPECT_EQ(m["renders"][0]["samples"], 48.0 * 48 * 64);
  EXPECT_EQ(m["build"]["identity"].get<std::string>().size(), 16u);

  const json seed = j.compare("a", "seed", 0, " --out " + j.path + "/maps");
  EXPECT_FALSE(seed["changed"]) << seed;
  EXPECT_TRUE(lists_input(seed, "setting", "ball/nefbm.seed"));
  EXPECT_TRUE(lists_input(seed, "job", "tiny")) << "the job file's bytes differ (its seed)";
  EXPECT_TRUE(fs::is_regular_file(image(seed, "ball")["heat_map"].get<std::string>()));

  j.scale_dhr(1.02);
  j.run("brighter", 8);
  const json brighter = j.compare("a", "brighter", 3);
  EXPECT_TRUE(brighter["changed"]);
  EXPECT_TRUE(image(brighter, "ball")["changed"]) << image(brighter, "ball");
  EXPECT_GT(image(brighter, "ball")["mean_change"].get<double>(), 0);
  EXPECT_FALSE(image(brighter, "grey")["changed"]) << image(brighter, "grey");
  EXPECT_TRUE(lists_input(brighter, "material", "dirt.yaml"));
  // The DHR spectrum 2% up: the albedo at every angle and the DHR in each channel, by 2%.
  int moved = 0;
  for (const json& m : brighter["materials"]) {
    EXPECT_EQ(m["id"], "0221");
    if (m["field"] == "lookup_l2_rel") continue;
    EXPECT_NEAR(std::stod(m["b"].get<std::string>()) / std::stod(m["a"].get<std::string>()), 1.02, 1e-3) << m;
    ++moved;
  }
  EXPECT_EQ(moved, 12) << brighter["materials"];
  EXPECT_FALSE(brighter["reproducibility_failure"]);

  j.scale_dhr(1.0 / 1.02);
  j.run("shallow", 8, 1);
  const json shallow = j.compare("seed", "shallow", 3);
  EXPECT_TRUE(image(shallow, "ball")["changed"]);
  EXPECT_FALSE(image(shallow, "grey")["changed"]);
  EXPECT_TRUE(lists_input(shallow, "setting", "ball/nefbm.max_depth"));
}

TEST(RunCompare, AnImageChangedUnderTheSameInputsIsAReproducibilityFailure) {
  TinyJob j;
  j.run("a", 7);
  fs::copy(j.run_dir("a"), j.run_dir("a2"), fs::copy_options::recursive);
  // The ball's pixels 5% brighter, its header and the manifest as they were:
  // what a renderer that is not deterministic would leave.
  const std::string exr = j.run_dir("a2") + "/ball/image.exr";
  const RenderedImage r = read_rendered_image(exr);
  ExrLayer beauty{"", 3, r.mean}, variance{"variance", 3, r.variance}, count{"count", 1, r.count};
  for (float& v : beauty.data) v *= 1.05f;
  write_exr(exr, r.width, r.height, {beauty, variance, count}, read_exr_attributes(exr, "nefbm."));
  const json c = j.compare("a", "a2", 3);
  EXPECT_TRUE(image(c, "ball")["changed"]);
  EXPECT_TRUE(c["inputs"].empty()) << c["inputs"];
  EXPECT_TRUE(c["reproducibility_failure"]);
}

TEST(RunCompare, ImagesInOneRunOnlyAndFoldersThatAreNoFinishedRunsAreSaid) {
  TinyJob j;
  j.run("a", 7);
  fs::copy(j.run_dir("a"), j.run_dir("b"), fs::copy_options::recursive);
  fs::remove_all(j.run_dir("b") + "/grey");
  const json c = j.compare("a", "b", 0);
  EXPECT_EQ(c["only_in_a"], json::array({"grey"}));
  EXPECT_EQ(c["images"].size(), 1u);

  fs::create_directories(j.run_dir("running"));
  test::write_bytes(j.run_dir("running") + "/run.json", "{}");
  auto r = test::run_nefbm("compare " + j.run_dir("a") + " " + j.run_dir("running"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(j.run_dir("running") + ": run: the run has not finished"), std::string::npos) << r.err;
  r = test::run_nefbm("compare " + j.path + " " + j.run_dir("a"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(j.path + ": run: not a run folder"), std::string::npos) << r.err;
  r = test::run_nefbm("compare " + j.run_dir("a") + " " + j.path + "/nowhere");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such run folder"), std::string::npos) << r.err;
  // latest names the last run.
  r = test::run_nefbm("compare " + j.path + "/res/tiny/latest " + j.run_dir("a") + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
}

// Run b is run a with every tile group of the ball `factor` times as slow.
void slow_down(const TinyJob& j, double factor) {
  fs::remove_all(j.run_dir("b"));
  fs::copy(j.run_dir("a"), j.run_dir("b"), fs::copy_options::recursive);
  json m = json::parse(test::read_bytes(j.run_dir("b") + "/manifest.json"));
  for (json& r : m["renders"]) {
    if (r["scene"] != "ball") continue;
    for (json& t : r["tile_seconds"]) t = t.get<double>() * factor;
    r["samples_per_second"] = r["samples_per_second"].get<double>() / factor;
  }
  test::write_bytes(j.run_dir("b") + "/manifest.json", m.dump(1));
}

bool slower(const json& c, const std::string& what) {
  for (const json& t : c["timing"])
    if (t["what"] == what) return t["slower"];
  ADD_FAILURE() << "no timing for " << what;
  return false;
}

TEST(RunCompare, ARenderMoreThanAFifthSlowerIsListed) {
  TinyJob j;
  j.run("a", 7);
  slow_down(j, 1.5);
  json c = j.compare("a", "b", 0);
  EXPECT_TRUE(slower(c, "render ball"));
  EXPECT_FALSE(slower(c, "render grey"));
  EXPECT_FALSE(c["changed"]) << "a slowdown is no change of the images";
  slow_down(j, 1.1);
  c = j.compare("a", "b", 0);
  EXPECT_FALSE(slower(c, "render ball"));
}

TEST(RunCompare, ARunWithCompareToWritesItsChangesAndItsPageOpensWithThem) {
  TinyJob j;
  j.run("first", 7, 5, "compare_to: previous\n");
  const json none = json::parse(test::read_bytes(j.run_dir("first") + "/compare/comparison.json"));
  EXPECT_TRUE(none["baseline"].is_null());
  EXPECT_NE(none["note"].get<std::string>().find("no earlier finished run"), std::string::npos);

  j.scale_dhr(1.02);
  j.run("second", 8, 5, "compare_to: previous\n");
  const json c = json::parse(test::read_bytes(j.run_dir("second") + "/compare/comparison.json"));
  EXPECT_EQ(c["baseline"], "first");
  EXPECT_TRUE(c["changed"]);
  EXPECT_TRUE(image(c, "ball")["changed"]);
  EXPECT_FALSE(image(c, "grey")["changed"]);
  for (const char* f : {"ball.a.png", "ball.z.png", "grey.a.png", "grey.z.png"})
    EXPECT_TRUE(fs::is_regular_file(j.run_dir("second") + "/compare/" + f)) << f;
  const std::string page = test::read_bytes(j.run_dir("second") + "/report.html");
  const size_t changes = page.find("<h2>Changes since first</h2>"), run = page.find("<h2>Run</h2>");
  ASSERT_NE(changes, std::string::npos);
  EXPECT_LT(changes, run);
  EXPECT_NE(page.find("compare/ball.z.png"), std::string::npos);
  EXPECT_NE(page.find("0221 G albedo_0"), std::string::npos);

  // A run id: that run, even when a later one exists; one that is not there is refused before any work.
  j.run("third", 9, 5, "compare_to: first\n");
  EXPECT_EQ(json::parse(test::read_bytes(j.run_dir("third") + "/compare/comparison.json"))["baseline"], "first");
  const auto r = j.try_run("fourth", 9, 5, "compare_to: nowhere\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("job.yaml:11:13: compare_to: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such run folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(j.run_dir("fourth") + "/manifest.json"));
}

}  // namespace nefbm
