#include "reports/run_manifest.h"

#include <gtest/gtest.h>

#include "support/temp_files.h"

namespace nefbm {

namespace {

void write(const std::string& path, const std::string& text) { test::write_bytes(path, text); }

}  // namespace

TEST(RunManifest, ManifestJsonAloneGivesTheOutcome) {
  test::TempDir d("run_manifest");
  const std::string run = d.path + "/job/r1";
  std::filesystem::create_directories(run);
  write(run + "/manifest.json", R"({"job": "quick", "run_id": "r1", "ok": true, "seconds": 2.5, "artifacts": []})");
  write(run + "/manifest.shard-0-of-2.json", R"({"artifacts": []})");  // ignored beside manifest.json
  const RunManifests r = read_run_manifests(run);
  ASSERT_EQ(r.manifests.size(), 1u);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_FALSE(is_sharded(r.manifests));
  const RunOutcome o = run_outcome(run, r.manifests);
  EXPECT_EQ(o.job, "quick");
  EXPECT_EQ(o.status, "ok");
  EXPECT_DOUBLE_EQ(o.seconds, 2.5);
  EXPECT_FALSE(o.date.empty());
}

TEST(RunManifest, ShardsInOrderSummedAndTheirProblemsSaid) {
  test::TempDir d("run_manifest");
  const std::string run = d.path + "/job/r2";
  std::filesystem::create_directories(run);
  write(run + "/manifest.shard-10-of-11.json", R"({"ok": true, "seconds": 1, "artifacts": []})");
  write(run + "/manifest.shard-2-of-11.json", R"({"ok": false, "seconds": 2, "artifacts": []})");
  write(run + "/manifest.shard-3-of-11.json", R"({"ok": true, "artifacts": "not an array"})");
  const RunManifests r = read_run_manifests(run);
  ASSERT_EQ(r.manifests.size(), 2u);
  EXPECT_EQ(r.manifests[0].file, "manifest.shard-2-of-11.json");  // by number, not by name
  EXPECT_EQ(r.problems, std::vector<std::string>{"manifest.shard-3-of-11.json is not a valid manifest."});
  const RunOutcome o = run_outcome(run, r.manifests);
  EXPECT_TRUE(o.sharded);
  EXPECT_EQ(o.status, "failed");
  EXPECT_EQ(o.job, "job");  // the folder's name where the manifests give none
  EXPECT_DOUBLE_EQ(o.seconds, 3.0);
}

TEST(RunManifest, NoManifestIsAProblemNotAnError) {
  test::TempDir d("run_manifest");
  const RunManifests r = read_run_manifests(d.path);
  EXPECT_TRUE(r.manifests.empty());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].find("No manifest.json in "), std::string::npos);
  EXPECT_EQ(run_outcome(d.path, r.manifests).status, "unknown");
}

}  // namespace nefbm
