// The graph's bodies on their own, called in plan order without a graph.

#include "artifact_bodies.h"

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "job_spec.h"
#include "run_graph.h"
#include "support/run_command.h"
#include "support/temp_files.h"
#include "util/overloaded.h"

namespace nefbm {

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;
const std::string kCatalog = kRoot + "/configs/materials";

// The furnace of Red Dirt (tables, alias maps, geometry) and a Lambertian
// sphere, each a few tile groups.
struct SmallJob : test::SpecDir {
  JobSpec job;
  Plan plan;
  SmallJob() : test::SpecDir("bodies") {
    write("lambert.yaml", "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 16, height: 16}\n"
                          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
    job = load_job_spec(write("job.yaml", "job: small\nseed: 7\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\n"
                                          "scenes:\n  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n"
                                          "    tile: 16\n  - scene: lambert.yaml\n    spp: 4\n    tile: 8\n"),
                        kCatalog);
    plan = make_plan(job, {kCatalog, 0, 1});
  }
  RunContext context(const std::string& results, RunState& state) const {
    return {&job, &plan, results + "/small/r", results + "/cache", kCatalog, &state};
  }
};

// Each artifact through its kind's body, in plan order.
std::vector<ArtifactRecord> run_in_order(const RunContext& run) {
  std::vector<ArtifactRecord> records(run.plan->nodes.size());
  for (const Artifact& a : run.plan->nodes) {
    ArtifactRecord& rec = records[a.id];
    std::visit(Overloaded{[&](const Artifact::Table& p) { TableBuilder{&run}(a, p, rec); },
                          [&](const Artifact::Alias& p) { AliasBuilder{&run}(a, p, rec); },
                          [&](const Artifact::Bvh& p) { GeometryBuilder{&run}(a, p, rec); },
                          [&](const Artifact::TileGroup& p) { TileGroupRenderer{&run}(a, p, rec); },
                          [&](const Artifact::Merge& p) { ImageMerger{&run}(a, p, rec); },
                          [&](const Artifact::Report& p) { ReportWriter{&run}(a, p, rec); }},
               a.payload);
  }
  return records;
}

}  // namespace

TEST(ArtifactBodies, InPlanOrderTheyMakeTheGraphsImages) {
  const SmallJob j;
  RunState state;
  const RunContext run = j.context(j.path + "/alone", state);
  for (const ArtifactRecord& r : run_in_order(run)) EXPECT_EQ(r.status, ArtifactStatus::done);
  RunOptions o;
  o.results_root = j.path + "/graph";
  o.run_id = "r";
  o.catalog_dir = kCatalog;
  ASSERT_TRUE(run_plan(j.job, j.plan, o).ok());
  for (const std::string scene : {"furnace", "lambert"}) {
    const std::string alone = run.run_dir + "/" + scene + "/image.exr";
    ASSERT_TRUE(std::filesystem::exists(alone)) << alone;
    EXPECT_EQ(test::slurp(alone), test::slurp(o.results_root + "/small/r/" + scene + "/image.exr")) << scene;
  }
}

TEST(ArtifactBodies, ATileGroupInTheStoreIsListedNotRenderedAgain) {
  const SmallJob j;
  RunState state;
  const RunContext run = j.context(j.path + "/results", state);
  const Artifact* group = nullptr;
  for (const Artifact& a : j.plan.nodes)
    if (a.kind() == ArtifactKind::tile && !group) group = &a;
  ASSERT_NE(group, nullptr);
  ArtifactRecord before;
  // A sharded run's merge renders nothing: a missing group fails.
  EXPECT_THROW(TileGroupRenderer({&run, false})(*group, *group->as<Artifact::TileGroup>(), before), std::runtime_error);
  run_in_order(run);
  ArtifactRecord again, listed;
  TileGroupRenderer({&run, false})(*group, *group->as<Artifact::TileGroup>(), again);
  EXPECT_EQ(again.status, ArtifactStatus::cached);
  CachedArtifact{&run}(*group, group->payload, listed);
  EXPECT_EQ(listed.status, ArtifactStatus::cached);
  ASSERT_EQ(listed.outputs.size(), 1u);
  EXPECT_TRUE(std::filesystem::is_regular_file(listed.outputs[0]));
}

}  // namespace nefbm
