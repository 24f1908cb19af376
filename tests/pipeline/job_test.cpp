// Jobs through the real binary: validation, planning, runs, resume after a
// kill, shards and merge; and failure isolation in the graph, in-process.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "job_spec.h"
#include "plan.h"
#include "run_graph.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using json = nlohmann::json;
using test::run_nefbm;

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;

struct JobDir : test::SpecDir {
  JobDir() : test::SpecDir("job") {}
};

// A small job: the furnace (Red Dirt) and a Lambertian-only scene.
std::string small_job(const JobDir& d, const std::string& extra_scene = "") {
  d.write("lambert.yaml",
          "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 16, height: 16}\n"
          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  return d.write("job.yaml", "job: small\nseed: 7\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\n"
                             "  - id: \"0901\"\n    resolution: 12x12x24\n"
                             "scenes:\n  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n    tile: 16\n"
                             "  - scene: lambert.yaml\n    spp: 4\n    tile: 8\n" + extra_scene);
}

json plan_of(const std::string& job) {
  const auto r = run_nefbm("plan " + job + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return json::parse(r.out);
}

std::map<std::string, int> count_kinds(const json& plan) {
  std::map<std::string, int> n;
  for (const json& node : plan["nodes"]) ++n[node["kind"].get<std::string>()];
  return n;
}

json manifest(const std::string& run_dir, const std::string& name = "manifest.json") {
  std::ifstream in(run_dir + "/" + name);
  return json::parse(in);
}

}  // namespace

TEST(Job, ShippedJobsValidate) {
  for (const char* j : {"quickstart", "nightly-catalog", "resolution-sweep", "grazing-energy", "paper-figures"}) {
    const auto r = run_nefbm("validate " + kRoot + "/jobs/" + j + ".yaml");
    EXPECT_EQ(r.status, 0) << j << ": " << r.err;
    // The materials it tabulates, however named: all: true is the whole
    // catalog, a sweep's its scenes' (it said "1 material", "0 materials").
    const std::string expect = std::string(j) == "nightly-catalog"    ? "(32 materials tabulated,"
                               : std::string(j) == "resolution-sweep" ? "(2 materials tabulated,"
                                                                      : " tabulated,";
    EXPECT_NE(r.out.find(expect), std::string::npos) << j << ": " << r.out;
  }
}

TEST(Job, EveryKindOfMistakeIsRefusedWithItsPlace) {
  JobDir d;
  small_job(d);
  struct Case { const char* what; std::string text; std::string expect; };
  const std::string head = "job: x\nscenes:\n  - scene: lambert.yaml\n";
  const std::vector<Case> cases{
      {"unknown key with suggestion", head + "    sampels: 4\n", ":4:5: scenes[0].sampels: unknown key"},
      {"suggestion text", head + "    spp: 4\n    max_dpeth: 3\n", "did you mean 'max_depth'"},
      {"wrong type", head + "    spp: many\n", ":4:10: scenes[0].spp: expected a number"},
      {"impossible value", head + "    spp: 0\n", "scenes[0].spp: must be an integer in [1,"},
      {"fractional", head + "    spp: 2.5\n", "scenes[0].spp: must be an integer"},
      {"integer written as a decimal", head + "    spp: 2.0\n", ":4:10: scenes[0].spp: must be an integer, got 2.0"},
      {"missing file", "job: x\nscenes:\n  - scene: nowhere.yaml\n    spp: 1\n", "no such scene file"},
      {"unknown id", "job: x\nmaterials:\n  - id: \"4242\"\n    resolution: 8x8x8\nscenes: []\nreports: [energy]\n", "bad.yaml:3:9: materials[0].id: no material with id \"4242\""},
      {"unknown id to render", head + "    spp: 1\n    for_each_material: [\"0221\", \"4242\"]\n", "bad.yaml:5:33: scenes[0].for_each_material[1]: no material with id \"4242\""},
      {"unquoted id to render", head + "    spp: 1\n    for_each_material: [0221]\n", ":5:25: scenes[0].for_each_material[0]: a catalog id must be a quoted string"},
      {"two entries for one material", "job: x\nmaterials:\n  - id: \"0221\"\n    resolution: 8x8x8\n  - id: \"0221\"\n    resolution: 10x10x20\nscenes: []\nreports: [energy]\n", ":5:5: materials[1]: a second entry for id \"0221\", also at line 3"},
      {"file name that is no scene name", "job: x\nscenes:\n  - scene: " + d.write("my.scene.yaml", test::read_bytes(d.path + "/lambert.yaml")) + "\n    spp: 1\n", ":3:12: scenes[0].scene: the scene's name, its file name less .yaml ('my.scene')"},
      {"a second document", head + "    spp: 1\n---\njob: y\n", "bad.yaml:5:1: a second YAML document"},
      {"id and file", "job: x\nmaterials:\n  - id: \"0221\"\n    file: mine.yaml\n    resolution: 8x8x8\nscenes: []\nreports: [energy]\n",
       ":3:5: materials[0]: give exactly one of id: \"NNNN\", all: true or file: MATERIAL.yaml"},
      {"missing material file", "job: x\nmaterials:\n  - file: mine.yaml\n    resolution: 8x8x8\nscenes: []\nreports: [energy]\n",
       ":3:11: materials[0].file: no such material file: "},
      {"unquoted id", "job: x\nmaterials:\n  - id: 0221\n    resolution: 8x8x8\nscenes: []\nreports: [energy]\n", "quoted string"},
      {"bad resolution", "job: x\nmaterials:\n  - id: \"0221\"\n    resolution: 8x8\nscenes: []\nreports: [energy]\n", ":4:17: materials[0].resolution"},
      // The same limit as the command line's --resolution (it was 1024 here, 4096 there).
      {"resolution extent over the limit", "job: x\nmaterials:\n  - id: \"0221\"\n    resolution: 4097x1x1\nscenes: []\nreports: [energy]\n",
       ":4:17: materials[0].resolution: expected MxNxR with each extent in 1..4096"},
      {"unknown sampling", head + "    spp: 1\n    sampling: mys\n", "did you mean 'mis'"},
      {"unknown brdf_values", head + "    spp: 1\n    brdf_values: modle\n",
       ":5:18: scenes[0].brdf_values: one of table, model, got 'modle'; did you mean 'model'?"},
      {"unknown sampler", head + "    spp: 1\n    sampler: sobl\n", ":5:14: scenes[0].sampler: one of sobol, independent, got 'sobl'; did you mean 'sobol'?"},
      {"unknown variance", head + "    spp: 1\n    variance: replicate\n",
       ":5:15: scenes[0].variance: one of replicates, samples, got 'replicate'; did you mean 'replicates'?"},
      {"replicates under independent", head + "    spp: 1\n    sampler: independent\n    variance: replicates\n",
       ":6:15: scenes[0].variance: replicates are for sampler: sobol"},
      {"a target without replicates", head + "    target_rel_error: 0.1\n    variance: samples\n",
       ":5:15: scenes[0].variance: target_rel_error under sobol needs variance: replicates"},
      {"unknown report", head + "    spp: 1\nreports: [enrgy]\n", "did you mean 'energy'"},
      {"compare_to a path", head + "    spp: 1\ncompare_to: ../other\n", ":5:13: compare_to: must be previous (the newest earlier finished run of this job) or a run id"},
      {"compare_to latest", head + "    spp: 1\ncompare_to: latest\n", ":5:13: compare_to: must be previous"},
      {"a scene named compare", "job: x\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n    name: compare\n", ":5:11: scenes[0].name: 'compare' is the name of the results' own compare folder"},
      {"bad job name", "job: a/b\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n", ":1:6: job: must be a name"},
      {"job name too long for a folder", "job: " + std::string(65, 'j') + "\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n",
       ":1:6: job: must be a name of letters, digits, '-' and '_', not starting with '-', at most 64 of them"},
      {"empty value", head + "    spp:\n", ":4:8: scenes[0].spp: has no value"},
      {"report of an unknown scene", head + "    spp: 1\nreports:\n  - {kind: convergence, scenes: [lambert, nope]}\n",
       ":6:43: reports[0].scenes[1]: no scene 'nope' in this job"},
      {"unknown root key", "job: x\nsceens: []\n", "did you mean 'scenes'"},
      {"zero budget", head + "    time_budget_s: 0\n", "scenes[0].time_budget_s: must lie in (0, 604800]"},
      {"seed over the limit", "job: x\nseed: 2147483648\n" + head.substr(7) + "    spp: 1\n", ":2:7: seed: must be an integer in [0, 2147483647], got 2147483648"},
      {"scene file error", "job: x\nscenes:\n  - scene: " + d.write("broken.yaml", "camera: {position: [0, 0, 0], look_at: [0, 0, 0]}\n") + "\n    spp: 1\n", "broken.yaml:1:"},
  };
  for (const Case& c : cases) {
    const std::string job = d.write("bad.yaml", c.text);
    const auto r = run_nefbm("validate " + job);
    EXPECT_EQ(r.status, 2) << c.what;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.what << ": " << r.err;
  }
}

// A material file of the user's own (nefbm fit's output, say) is tabulated
// and reported like a catalog one, under the id inside it.
TEST(Job, AMaterialFileOfTheUsersOwnIsTabulatedAndReported) {
  JobDir d;
  std::string text = test::read_bytes(kRoot + "/configs/materials/0221-red-dirt.yaml");
  text.replace(text.find("id: \"0221\""), std::string("id: \"0221\"").size(), "id: \"9001\"");
  d.write("fitted.yaml", text);
  const std::string job = d.write("job.yaml", "job: mine\nmaterials:\n  - file: fitted.yaml\n    resolution: 8x8x16\n"
                                               "scenes: []\nreports: [energy]\n");
  const auto r = run_nefbm("run " + job + " --results " + d.path + "/results");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string energy = d.path + "/results/mine/latest/reports/energy";
  EXPECT_TRUE(std::filesystem::exists(energy + "/albedo_9001.svg"));
  std::ifstream in(energy + "/energy.json");
  const json e = json::parse(in);
  ASSERT_FALSE(e.empty());
  for (const json& ch : e) EXPECT_EQ(ch["material"], "9001");
}

TEST(Job, PlanLeavesOutWhatNoSceneNeeds) {
  JobDir d;
  const json p = plan_of(small_job(d));
  std::set<std::string> tabulated;
  for (const json& n : p["nodes"])
    if (n["kind"] == "table") tabulated.insert(n["material"].get<std::string>());
  // 0901 is listed but no scene uses it and there is no report: not tabulated.
  EXPECT_EQ(tabulated, std::set<std::string>{"0221"});
  const auto n = count_kinds(p);
  EXPECT_EQ(n.at("table"), 3);
  EXPECT_EQ(n.at("alias"), 3);  // the furnace samples the BRDF (mis)
  EXPECT_EQ(n.at("bvh"), 2);
  EXPECT_EQ(n.at("merge"), 2);
  EXPECT_EQ(n.at("tile"), 16 + 4);  // furnace 64x64 in 16s, lambert 16x16 in 8s
  for (const json& e : p["edges"]) EXPECT_LT(e[0].get<int>(), e[1].get<int>());
}

TEST(Job, LightAndCosineScenesGetNoAliasMaps) {
  JobDir d;
  small_job(d);
  const std::string job = d.write("light.yaml", "job: l\nscenes:\n  - scene: " + kRoot +
                                                    "/configs/scenes/furnace.yaml\n    spp: 1\n    sampling: light\n"
                                                    "  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    name: furnace-cosine\n    spp: 2\n    sampling: cosine\n");
  const auto n = count_kinds(plan_of(job));
  EXPECT_EQ(n.at("table"), 3);  // shared by both scenes
  EXPECT_EQ(n.count("alias"), 0u);
  const auto lambert = count_kinds(plan_of(d.write("lam.yaml", "job: m\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n")));
  EXPECT_EQ(lambert.count("table"), 0u);
  EXPECT_EQ(lambert.count("alias"), 0u);
}

TEST(Job, SweepPointsShareTheirWork) {
  JobDir d;
  small_job(d);
  const std::string job = d.write("sweep.yaml", "job: s\nscenes:\n  - scene: " + kRoot +
                                                    "/configs/scenes/furnace.yaml\n    spp: 4\n    tile: 64\n"
                                                    "sweep:\n  resolution: [8x8x16, 12x12x24]\n  spp: [1, 2, 4]\n");
  const auto n = count_kinds(plan_of(job));
  EXPECT_EQ(n.at("table"), 6);   // 2 resolutions x 3 channels, not x 3 spp
  EXPECT_EQ(n.at("alias"), 6);
  EXPECT_EQ(n.at("bvh"), 2);     // one geometry per set of tables
  EXPECT_EQ(n.at("merge"), 6);   // every point has its image
  EXPECT_EQ(n.at("tile"), 6);
}

TEST(Job, RerunComputesNothingAndImagesMatch) {
  JobDir d;
  const std::string job = small_job(d);
  const std::string root = d.path + "/results";
  const auto first = run_nefbm("--results " + root + " run " + job + " --run-id a --threads 2");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto second = run_nefbm("--results " + root + " run " + job + " --run-id b --threads 1");
  ASSERT_EQ(second.status, 0) << second.err;
  const json m = manifest(root + "/small/b");
  for (const json& a : m["artifacts"]) {
    if (a["kind"] == "table" || a["kind"] == "alias" || a["kind"] == "tile") {
      EXPECT_EQ(a["status"], "cached") << a["label"];
      // Still with the cached file it stands for (it listed none).
      ASSERT_EQ(a["outputs"].size(), 1u) << a["label"];
      EXPECT_TRUE(std::filesystem::is_regular_file(a["outputs"][0].get<std::string>())) << a["label"];
    }
  }
  EXPECT_EQ(read_exr_rgb(root + "/small/a/furnace/image.exr").rgb, read_exr_rgb(root + "/small/b/furnace/image.exr").rgb);
  EXPECT_TRUE(std::filesystem::exists(root + "/small/b/lambert/preview.png"));
  EXPECT_TRUE(std::filesystem::is_symlink(root + "/small/latest"));
}

// And so is where the variance comes from (sobol's replicates or its samples).
TEST(Job, TheSamplerIsInTheTileKeyTheManifestAndTheImage) {
  JobDir d;
  const std::string scene = "job: s\nscenes:\n  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n";
  const std::string sobol = d.write("sobol.yaml", scene), independent = d.write("independent.yaml", scene + "    sampler: independent\n"),
                    single = d.write("single.yaml", scene + "    variance: samples\n");
  const std::string root = d.path + "/results";
  ASSERT_EQ(run_nefbm("--results " + root + " run " + sobol + " --run-id a").status, 0);
  const auto second = run_nefbm("--results " + root + " run " + independent + " --run-id b");
  ASSERT_EQ(second.status, 0) << second.err;
  const auto third = run_nefbm("--results " + root + " run " + single + " --run-id c");
  ASSERT_EQ(third.status, 0) << third.err;
  for (const char* run : {"a", "b", "c"}) {
    const bool ind = std::string(run) == "b", replicated = std::string(run) == "a";
    EXPECT_EQ(read_exr_attribute(root + "/s/" + run + "/furnace/image.exr", "nefbm.variance"),
              replicated ? "4 replicates" : "samples");
    int tiles = 0, images = 0;
    const json m = manifest(root + "/s/" + run);
    for (const json& a : m["artifacts"]) {
      if (a["kind"] == "tile") {
        ++tiles;
        EXPECT_EQ(a["status"], "done") << run << " " << a["label"];  // never the other sampler's tile
      }
      if (a["kind"] == "merge") {
        ++images;
        EXPECT_EQ(a["sampler"], ind ? "independent" : "sobol") << run;
        EXPECT_EQ(a["error_replicates"], replicated ? 4 : 1) << run;
      }
    }
    EXPECT_GT(tiles, 0);
    EXPECT_EQ(images, 1);
    EXPECT_EQ(read_exr_attribute(root + "/s/" + run + "/furnace/image.exr", "nefbm.sampler"), ind ? "independent" : "sobol");
  }
  EXPECT_NE(read_exr_rgb(root + "/s/a/furnace/image.exr").rgb, read_exr_rgb(root + "/s/b/furnace/image.exr").rgb);
  EXPECT_NE(read_exr_rgb(root + "/s/a/furnace/image.exr").rgb, read_exr_rgb(root + "/s/c/furnace/image.exr").rgb);
}

TEST(Job, ResumesAfterKillNineWithTheSameImage) {
  JobDir d;
  // Enough tiles that a kill lands mid-run.
  const std::string job = d.write("big.yaml", "job: big\nseed: 3\nscenes:\n  - scene: " + kRoot +
                                                  "/configs/scenes/furnace.yaml\n    spp: 192\n    tile: 4\n");
  const std::string ref = d.path + "/ref", cut = d.path + "/cut";
  ASSERT_EQ(run_nefbm("--results " + ref + " run " + job + " --run-id r --threads 2").status, 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(NEFBM_BIN, NEFBM_BIN, "--results", cut.c_str(), "run", job.c_str(), "--run-id", "r", "--threads", "2",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill once some tiles are on disk.
  const std::string tiles = cut + "/cache/tile";
  for (int i = 0; i < 400; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (std::filesystem::exists(tiles) && test::files_in(tiles) >= 3) break;
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const bool killed = WIFSIGNALED(status);
  EXPECT_TRUE(killed) << "the run finished before the kill: make the job longer";
  int done_before = 0;  // finished tiles, not the temporaries of those being written
  if (std::filesystem::exists(tiles))
    for (const auto& e : std::filesystem::directory_iterator(tiles)) done_before += e.path().extension() == ".tile";
  EXPECT_FALSE(std::filesystem::exists(cut + "/big/r/furnace/image.exr") && killed) << "image already final before the kill";
  const auto resumed = run_nefbm("--results " + cut + " run " + job + " --run-id r --threads 2");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  int cached = 0;
  const json m = manifest(cut + "/big/r");
  for (const json& a : m["artifacts"]) cached += a["kind"] == "tile" && a["status"] == "cached";
  if (killed) {
    EXPECT_EQ(cached, done_before);
  }
  EXPECT_EQ(read_exr_rgb(ref + "/big/r/furnace/image.exr").rgb, read_exr_rgb(cut + "/big/r/furnace/image.exr").rgb);
  // The killed run's temporaries were swept, and every file under a final name is whole.
  for (const auto& e : std::filesystem::recursive_directory_iterator(cut)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    if (e.path().extension() == ".tile") {
      EXPECT_GT(std::filesystem::file_size(e.path()), 48u) << e.path();
    }
  }
}

// The graph itself, in-process and without the run's up-front checks: a
// scene whose geometry cannot be built (here a mesh that is no OBJ) fails
// its own branch; its tiles and image are skipped and the other scenes are
// written.
TEST(Job, AFailingSceneFailsOnlyItsBranch) {
  JobDir d;
  d.write("garbage.obj", "this is not an OBJ file\n");
  d.write("bad-mesh.yaml", "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                           "objects: [{type: mesh, file: garbage.obj, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  const std::string catalog = kRoot + "/configs/materials";
  const JobSpec job = load_job_spec(small_job(d, "  - scene: bad-mesh.yaml\n    spp: 1\n"), catalog);
  const Plan plan = make_plan(job, {catalog, 0, 1});
  RunOptions o;
  o.results_root = d.path + "/results";
  o.run_id = "f";
  o.catalog_dir = catalog;
  const RunReport r = run_plan(job, plan, o);
  EXPECT_FALSE(r.ok());
  std::map<std::string, const ArtifactRecord*> by_label;
  for (const Artifact& a : plan.nodes) by_label[a.label] = &r.records[a.id];
  ASSERT_EQ(by_label.count("bvh bad-mesh"), 1u);
  EXPECT_EQ(by_label["bvh bad-mesh"]->status, ArtifactStatus::failed);
  EXPECT_NE(by_label["bvh bad-mesh"]->error.find("garbage.obj: file: OBJ mesh has no faces"), std::string::npos)
      << by_label["bvh bad-mesh"]->error;
  EXPECT_EQ(by_label["tile bad-mesh #0"]->status, ArtifactStatus::skipped);
  EXPECT_EQ(by_label["merge bad-mesh"]->status, ArtifactStatus::skipped);
  EXPECT_EQ(by_label["merge furnace"]->status, ArtifactStatus::done);
  EXPECT_EQ(by_label["merge lambert"]->status, ArtifactStatus::done);
  EXPECT_TRUE(std::filesystem::exists(o.results_root + "/small/f/furnace/image.exr"));
  EXPECT_TRUE(std::filesystem::exists(o.results_root + "/small/f/lambert/image.exr"));
  EXPECT_FALSE(std::filesystem::exists(o.results_root + "/small/f/bad-mesh/image.exr"));
}

// The files a scene names (meshes, textures, its environment map) are read
// and checked before any work: a bad one exits 2 at validate and at run, and
// the run writes nothing.
TEST(Job, ABadMeshOrImageIsRefusedBeforeAnyWork) {
  JobDir d;
  d.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  std::vector<float> px(3 * 4 * 2, 0.5f);
  px[3 * 5 + 1] = -1.0f;  // pixel (1, 1), G
  write_exr(d.path + "/sky.exr", 4, 2, {{"", 3, px}}, {});
  const std::string head = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n";
  d.write("mesh.yaml", head + "objects: [{type: mesh, file: bad.obj, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  d.write("sky.yaml", head + "lights: [{type: environment, radiance: [1, 1, 1], map: sky.exr}]\n"
                             "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  const std::string root = d.path + "/results";
  for (const auto& [scene, expect] : {std::pair<std::string, std::string>{"mesh", "/bad.obj:4:7: f: vertex 7 does not exist: the file has 3 vertices"},
                                      {"sky", "/sky.exr: file: pixel (1, 1) channel G is -1"}}) {
    const std::string job = small_job(d, "  - scene: " + scene + ".yaml\n    spp: 1\n");
    for (const std::string& command : {"validate " + job, "--results " + root + " run " + job + " --run-id x"}) {
      const auto r = run_nefbm(command);
      EXPECT_EQ(r.status, 2) << command;
      EXPECT_NE(r.err.find(d.path + expect), std::string::npos) << command << ": " << r.err;
      // With the scene line that names the file.
      const std::string named = scene == "mesh" ? "/mesh.yaml:3:30 (objects[0].file)" : "/sky.yaml:3:56 (lights[0].map)";
      EXPECT_NE(r.err.find("; the file is named at " + d.path + named), std::string::npos) << command << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(root + "/small")) << scene;
  }
}

// Tiles are keyed by the bytes of every file the scene reads: a changed
// environment map renders again (never the old map's cached tiles), and two
// scenes of equal content share their tiles but each gets its own image.
TEST(Job, TilesFollowTheFilesASceneNamesAndEqualScenesEachGetTheirImage) {
  JobDir d;
  const auto sky = [&](float v) { write_exr(d.path + "/sky.exr", 4, 2, {{"", 3, std::vector<float>(3 * 4 * 2, v)}}, {}); };
  const std::string text = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                           "lights: [{type: environment, radiance: [1, 1, 1], map: sky.exr}]\n"
                           "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  d.write("one.yaml", text);
  d.write("two.yaml", text);
  const std::string job = d.write("env.yaml", "job: env\nscenes:\n  - scene: one.yaml\n    spp: 2\n  - scene: two.yaml\n    spp: 2\n");
  const std::string root = d.path + "/results";
  sky(1.0f);
  const json plan = plan_of(job);
  EXPECT_EQ(count_kinds(plan).at("tile"), 1);   // the same work...
  EXPECT_EQ(count_kinds(plan).at("merge"), 2);  // ...and an image for each scene
  ASSERT_EQ(run_nefbm("--results " + root + " run " + job + " --run-id a").status, 0);
  const std::vector<float> bright = read_exr_rgb(root + "/env/a/one/image.exr").rgb;
  EXPECT_EQ(read_exr_rgb(root + "/env/a/two/image.exr").rgb, bright);
  sky(0.25f);
  ASSERT_EQ(run_nefbm("--results " + root + " run " + job + " --run-id b").status, 0);
  const json rerun = manifest(root + "/env/b");
  for (const json& a : rerun["artifacts"])
    if (a["kind"] == "tile") {
      EXPECT_EQ(a["status"], "done") << a["label"];
    }
  const std::vector<float> dim = read_exr_rgb(root + "/env/b/one/image.exr").rgb;
  ASSERT_EQ(dim.size(), bright.size());
  for (size_t i = 0; i < dim.size(); ++i) EXPECT_NEAR(dim[i], 0.25f * bright[i], 1e-6f * bright[i]) << i;
}

TEST(Job, ShardsMergeToTheUnshardedImage) {
  JobDir d;
  const std::string job = small_job(d);
  const std::string whole = d.path + "/whole", shards = d.path + "/shards";
  // The whole run names its job by a path with `..` in it; the merge reads it
  // by the absolute path the run stored.
  std::filesystem::create_directories(d.path + "/sub");
  ASSERT_EQ(run_nefbm("--results " + whole + " run " + d.path + "/sub/../job.yaml --run-id w").status, 0);
  for (int i = 0; i < 3; ++i) {
    const auto r = run_nefbm("--results " + shards + " run " + job + " --run-id s --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(shards + "/small/s/furnace/image.exr"));  // shards do not merge
  EXPECT_EQ(run_nefbm("merge " + shards + "/small/s --threads -2").status, 2);  // as run refuses it
  const auto m = run_nefbm("merge " + shards + "/small/s");
  ASSERT_EQ(m.status, 0) << m.err;
  for (const char* scene : {"furnace", "lambert"}) {
    const std::string w = whole + "/small/w/" + std::string(scene) + "/image.exr",
                      s = shards + "/small/s/" + std::string(scene) + "/image.exr";
    EXPECT_EQ(read_exr_rgb(w).rgb, read_exr_rgb(s).rgb) << scene;
    // Headers too: the file is the same byte for byte.
    EXPECT_EQ(test::slurp(w), test::slurp(s)) << scene << ": " << read_exr_attribute(w, "nefbm.scene") << " vs "
                                              << read_exr_attribute(s, "nefbm.scene");
  }
  // A clamped image says it is, and at what luminance; an unclamped one has no such attribute.
  const std::string clamped = small_job(d, "    clamp: 0.1\n");
  ASSERT_EQ(run_nefbm("--results " + d.path + "/clamped run " + clamped + " --run-id c").status, 0);
  EXPECT_EQ(read_exr_attribute(d.path + "/clamped/small/c/lambert/image.exr", "nefbm.clamp"), "0.1");
  EXPECT_EQ(read_exr_attribute(whole + "/small/w/lambert/image.exr", "nefbm.clamp"), "");
  // The image names its materials with their tables.
  EXPECT_EQ(read_exr_attribute(whole + "/small/w/furnace/image.exr", "nefbm.materials"), "0221 Red Dirt at 12x12x24");
  EXPECT_EQ(read_exr_attribute(whole + "/small/w/lambert/image.exr", "nefbm.materials"), "lambert [0.5, 0.5, 0.5]");
  EXPECT_EQ(run_nefbm("run " + job + " --shard 3/3").status, 2);
  // Merging before every shard ran fails and says so.
  const std::string part = d.path + "/part";
  run_nefbm("--results " + part + " run " + job + " --run-id p --shard 0/2");
  const auto early = run_nefbm("merge " + part + "/small/p");
  EXPECT_NE(early.status, 0);
  EXPECT_NE(early.err.find("run every shard first"), std::string::npos) << early.err;
}

}  // namespace nefbm

namespace nefbm {

TEST(Job, TimeBudgetChoosesSppOncePerRun) {
  JobDir d;
  small_job(d);
  const std::string job = d.write("budget.yaml", "job: b\nscenes:\n  - scene: lambert.yaml\n    time_budget_s: 0.05\n    tile: 4\n");
  EXPECT_EQ(run_nefbm("validate " + job).status, 0);
  EXPECT_EQ(run_nefbm("validate " + d.write("both.yaml", "job: b\nscenes:\n  - scene: lambert.yaml\n    spp: 2\n    time_budget_s: 1\n")).status, 2);
  const std::string root = d.path + "/results";
  // Two shards of one run calibrate independently; the first choice is kept and both use it.
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run_nefbm("--results " + root + " run " + job + " --run-id r --shard " + std::to_string(i) + "/2").status, 0);
  std::ifstream in(root + "/b/r/budget/lambert.spp");
  int spp = 0;
  in >> spp;
  EXPECT_GE(spp, 1);
  const auto m = run_nefbm("merge " + root + "/b/r");
  ASSERT_EQ(m.status, 0) << m.err;
  const std::string exr = root + "/b/r/lambert/image.exr";
  EXPECT_EQ(read_exr_attribute(exr, "nefbm.spp"), std::to_string(spp));
  // Resuming the run keeps its choice.
  ASSERT_EQ(run_nefbm("--results " + root + " run " + job + " --run-id r").status, 0);
  EXPECT_EQ(read_exr_attribute(exr, "nefbm.spp"), std::to_string(spp));
  // A choice made before the job was edited is not this run's: the run
  // chooses again, and a merge, which cannot, refuses it.
  const std::string stale = test::read_bytes(root + "/b/r/budget/lambert.spp");
  d.write("budget.yaml", "job: b\nscenes:\n  - scene: lambert.yaml\n    time_budget_s: 0.02\n    tile: 4\n");
  const auto merged = run_nefbm("merge " + root + "/b/r");
  EXPECT_EQ(merged.status, 2);
  EXPECT_NE(merged.err.find("lambert.spp: budget: chosen for other contents of the job"), std::string::npos) << merged.err;
  const auto again = run_nefbm("--results " + root + " run " + job + " --run-id r");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("lambert.spp was chosen for other inputs: choosing the spp again"), std::string::npos) << again.err;
  EXPECT_NE(test::read_bytes(root + "/b/r/budget/lambert.spp"), stale);
}

TEST(Job, TwoScenesWithOneOutputFolderAreRefused) {
  JobDir d;
  const std::string furnace = "  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 1\n";
  const auto r = run_nefbm("validate " + d.write("twice.yaml", "job: t\nscenes:\n" + furnace + furnace));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("twice.yaml:5:5: scenes[1]: a second scene named 'furnace'"), std::string::npos) << r.err;
  const auto ok = run_nefbm("validate " + d.write("named.yaml", "job: t\nscenes:\n" + furnace + furnace + "    name: again\n"));
  EXPECT_EQ(ok.status, 0) << ok.err;
}

}  // namespace nefbm
