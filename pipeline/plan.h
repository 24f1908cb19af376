#pragma once
// The planner: a job becomes the artifacts it needs and nothing else. Tables
// only for materials some scene or report uses, alias maps only where a scene
// samples the BRDF, one scene geometry per distinct set of tables, tiles and a
// merge per (scene, sweep point), reports. Every artifact has a key (a hash of
// exactly what it depends on); equal keys are one artifact, so nothing is
// computed twice across scenes or sweep points.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "job_spec.h"
#include "render/film.h"
#include "util/hash.h"

namespace nefbm {

enum class ArtifactKind { table, alias, bvh, tile, merge, report };
const char* kind_name(ArtifactKind k);

// One point of the sweep (or the job itself when there is no sweep).
struct SweepPoint {
  std::string name;  // "" without a sweep, else e.g. "r40x40x80_spp64"
  bool has_resolution = false;
  Resolution resolution;
  int spp = 0;  // 0: each scene's own
};

struct Artifact {
  int id = 0;
  ArtifactKind kind = ArtifactKind::table;
  std::string label;  // readable and unique, e.g. "tile vases/r40x40x80_spp64 #12"
  Hash128 key;
  std::vector<int> deps;
  // What it is about (empty / -1 where it does not apply).
  std::string material, material_file, channel, resolution, scene, point;
  int scene_index = -1, point_index = -1, tile_index = -1, bvh = -1, report_index = -1;
  bool alias = false;  // a bvh: its scene's materials carry alias maps
  // A tile artifact is a group of consecutive tiles, large enough that its
  // checkpoint costs little next to its rendering (see plan.cpp).
  std::vector<TileRect> rects;
  int channel_index = -1;
  // A report: the table (or alias map) ids of each material it reads, R, G, B.
  std::vector<std::array<int, 3>> table_sets;
  // A report that renders scenes itself (convergence): each scene's index in
  // the job and its geometry artifact, one entry a scene even where two
  // scenes share one geometry.
  std::vector<std::pair<int, int>> report_scenes;
};

struct Plan {
  std::vector<SweepPoint> points;
  std::vector<Artifact> nodes;  // in dependency order: every dep has a smaller id
};

struct PlanOptions {
  std::string catalog_dir;
  int shard_index = 0, shard_count = 1;  // run tiles with index % count == index; count 1: all
};

Plan make_plan(const JobSpec& job, const PlanOptions& o);

// The per-channel resolutions material `material_id` is tabulated at for a
// sweep point: the point's own, else its entry in the job (by id, else the
// `all: true` entry), else 40x40x80.
ChannelResolutions resolution_for(const JobSpec& job, const SweepPoint& p, const std::string& material_id);

}  // namespace nefbm
