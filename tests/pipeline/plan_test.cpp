// The plan's typed payloads and their JSON.

#include "plan.h"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_files.h"

namespace nefbm {

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;
const std::string kCatalog = kRoot + "/configs/materials";

// The furnace of Red Dirt at two swept resolutions, 4 spp.
JobSpec swept_furnace(const test::SpecDir& d) {
  return load_job_spec(d.write("job.yaml", "job: swept\nseed: 3\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\n"
                                           "sweep:\n  resolution: [8x8x16, 10x10x20]\n"
                                           "scenes:\n  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n"
                                           "    tile: 16\n"),
                       kCatalog);
}

}  // namespace

// A scene rendered with the model's values is another image: its geometry
// (materials) and tiles have keys of their own, and the manifest's label says so.
TEST(Plan, ModelValuesHaveTheirOwnGeometryAndTiles) {
  const test::SpecDir d("plan");
  const std::string scene = "  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n    tile: 32\n";
  const JobSpec job = load_job_spec(d.write("values.yaml", "job: v\nscenes:\n" + scene + scene +
                                                                "    name: furnace-model\n    brdf_values: model\n"),
                                    kCatalog);
  ASSERT_EQ(job.scenes.size(), 2u);
  EXPECT_EQ(job.scenes[0].values, BrdfValues::table);
  EXPECT_EQ(job.scenes[1].values, BrdfValues::model);
  const Plan plan = make_plan(job, {kCatalog, 0, 1});
  std::map<int, std::vector<std::string>> bvh, tiles;
  for (const Artifact& a : plan.nodes) {
    if (const auto* b = a.as<Artifact::Bvh>()) {
      bvh[b->scene_index].push_back(a.key.hex());
      EXPECT_EQ(a.label.find("(model values)") != std::string::npos, b->scene_index == 1) << a.label;
    }
    if (const auto* t = a.as<Artifact::TileGroup>()) tiles[t->scene_index].push_back(a.key.hex());
  }
  ASSERT_EQ(bvh[0].size(), 1u);
  ASSERT_EQ(bvh[1].size(), 1u);
  EXPECT_NE(bvh[0], bvh[1]);
  ASSERT_FALSE(tiles[0].empty());
  for (const std::string& k : tiles[0]) EXPECT_EQ(std::count(tiles[1].begin(), tiles[1].end(), k), 0);
}

TEST(Plan, PayloadsCarryTheirResolutionAndTiles) {
  const test::SpecDir d("plan");
  const JobSpec job = swept_furnace(d);
  const Plan plan = make_plan(job, {kCatalog, 0, 1});
  std::vector<Resolution> tabulated;
  int covered = 0;
  for (const Artifact& a : plan.nodes) {
    if (const auto* t = a.as<Artifact::Table>()) tabulated.push_back(t->resolution);
    if (const auto* t = a.as<Artifact::TileGroup>()) {
      EXPECT_EQ(plan.nodes[t->bvh].kind(), ArtifactKind::bvh);
      EXPECT_EQ(a.deps, std::vector<int>{t->bvh});
      for (const TileRect& r : t->rects) covered += r.width() * r.height();
    }
    if (const auto* al = a.as<Artifact::Alias>()) {
      ASSERT_EQ(a.deps.size(), 1u);
      EXPECT_EQ(plan.nodes[a.deps[0]].as<Artifact::Table>()->resolution, al->resolution);
    }
  }
  EXPECT_EQ(covered, 2 * 64 * 64);  // the 64 x 64 furnace at each sweep point, every pixel once
  EXPECT_EQ(std::count(tabulated.begin(), tabulated.end(), Resolution{8, 8, 16}), 3);  // R, G, B
  EXPECT_EQ(std::count(tabulated.begin(), tabulated.end(), Resolution{10, 10, 20}), 3);
  EXPECT_EQ(std::count(tabulated.begin(), tabulated.end(), Resolution{12, 12, 24}), 0);  // the sweep overrides it
}

TEST(Plan, JsonShowsEachKindsFields) {
  const test::SpecDir d("plan");
  const JobSpec job = swept_furnace(d);
  const Plan plan = make_plan(job, {kCatalog, 0, 1});
  const nlohmann::json j = nlohmann::json::parse(plan_json(job, plan));
  ASSERT_EQ(j["nodes"].size(), plan.nodes.size());
  for (const nlohmann::json& n : j["nodes"]) {
    const Artifact& a = plan.nodes[n["id"].get<int>()];
    EXPECT_EQ(n["kind"], kind_name(a.kind()));
    EXPECT_EQ(n["key"], a.key.hex());
    if (const auto* t = a.as<Artifact::Table>()) {
      EXPECT_EQ(n["material"], "0221");
      EXPECT_EQ(n["resolution"], t->resolution.str());
      EXPECT_EQ(n["channel"], default_channels()[t->channel_index].name);
      EXPECT_FALSE(n.contains("scene"));
    }
    if (const auto* t = a.as<Artifact::TileGroup>()) {
      EXPECT_EQ(n["scene"], "furnace");
      EXPECT_EQ(n["sweep_point"], plan.points[t->point_index].name);
      EXPECT_EQ(n["tile"], t->index);
      EXPECT_EQ(n["tiles"], t->rects.size());
    }
    if (a.kind() == ArtifactKind::bvh) {
      EXPECT_EQ(n["scene"], "furnace");
      EXPECT_FALSE(n.contains("sweep_point"));
    }
  }
  size_t edges = 0;
  for (const Artifact& a : plan.nodes) edges += a.deps.size();
  EXPECT_EQ(j["edges"].size(), edges);
}

}  // namespace nefbm
