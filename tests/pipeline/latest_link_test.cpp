// <results>/<job>/latest through the real binary: it points at the last run
// without failures, so a failed night leaves it on the last good pictures.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using test::run_nefbm;

namespace fs = std::filesystem;

namespace {

constexpr const char* kCamera = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                "lights: [{type: environment, radiance: [1, 1, 1]}]\n";

}  // namespace

TEST(LatestLink, PointsAtTheLastRunWithoutFailures) {
  test::SpecDir d("latest_link");
  const std::string good = std::string(kCamera) +
                           "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  const std::string job = d.write("job.yaml", "job: nightly\nscenes:\n  - scene: scene.yaml\n    spp: 1\n");
  const std::string results = d.path + "/results", latest = results + "/nightly/latest";
  const auto night = [&](const std::string& run_id) {
    return run_nefbm("--results " + results + " run " + job + " --run-id " + run_id).status;
  };
  d.write("scene.yaml", good);
  ASSERT_EQ(night("monday"), 0);
  EXPECT_EQ(fs::read_symlink(latest), "monday");
  // On Tuesday the image cannot be written (a file stands where its folder
  // goes): the run exits 1, latest stays on Monday.
  fs::create_directories(results + "/nightly/tuesday");
  std::ofstream(results + "/nightly/tuesday/scene") << "not a folder";
  EXPECT_EQ(night("tuesday"), 1);
  EXPECT_TRUE(fs::exists(results + "/nightly/tuesday/manifest.json"));
  EXPECT_EQ(fs::read_symlink(latest), "monday");
  // Wednesday's run has its folder.
  ASSERT_EQ(night("wednesday"), 0);
  EXPECT_EQ(fs::read_symlink(latest), "wednesday");
  // A shard never moves it: the merge does, when it has no failures.
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id thursday --shard 0/2").status, 0);
  EXPECT_EQ(fs::read_symlink(latest), "wednesday");
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id thursday --shard 1/2").status, 0);
  ASSERT_EQ(run_nefbm("merge " + results + "/nightly/thursday").status, 0);
  EXPECT_EQ(fs::read_symlink(latest), "thursday");
  for (const auto& e : fs::directory_iterator(results + "/nightly"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// A real folder where the link goes is left alone: the run says so and
// exits 1 (it exited 0 and left a temporary link beside it).
TEST(LatestLink, ARealFolderNamedLatestIsSaidAndFailsTheRun) {
  test::SpecDir d("latest_folder");
  d.write("scene.yaml", std::string(kCamera) +
                            "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  const std::string job = d.write("job.yaml", "job: nightly\nscenes:\n  - scene: scene.yaml\n    spp: 1\n");
  const std::string results = d.path + "/results";
  fs::create_directories(results + "/nightly/latest/mine");
  const auto r = run_nefbm("--results " + results + " run " + job + " --run-id monday");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(results + "/nightly/latest is a real folder"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(results + "/nightly/latest/mine"));
  EXPECT_TRUE(fs::exists(results + "/nightly/monday/scene/image.exr"));
  for (const auto& e : fs::directory_iterator(results + "/nightly"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace nefbm
