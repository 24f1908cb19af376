#pragma once
// The planner: a job becomes the artifacts it needs and nothing else. Tables
// only for materials some scene or report uses, alias maps only where a scene
// samples the BRDF, one scene geometry per distinct set of tables, tiles and a
// merge per (scene, sweep point), reports. Every artifact has a key (a hash of
// exactly what it depends on); equal keys are one artifact, so nothing is
// computed twice across scenes or sweep points.

#include <array>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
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

// What each kind of artifact is about: its payload in the plan.
namespace payload {

// One material's table for one channel at one resolution.
struct Table {
  std::string material, material_file;  // the material's id and its file
  int channel_index = 0;                // into default_channels(): R, G, B
  Resolution resolution;
};
// That table's alias maps; the table is the alias artifact's one dep.
struct Alias : Table {};
// One scene's geometry (and its tables) at one sweep point; its deps are
// the tables and, with alias maps, their alias maps.
struct Bvh {
  int scene_index = 0, point_index = 0;
  bool alias = false;  // its scene's materials carry alias maps
};
// Consecutive tiles of one scene at one sweep point, as many as make its
// checkpoint cost little next to its rendering (see plan.cpp).
struct TileGroup {
  int scene_index = 0, point_index = 0;
  int bvh = 0;    // the geometry artifact it renders, its one dep
  int index = 0;  // of the group among the scene's
  std::vector<TileRect> rects;
};
// One scene's image at one sweep point, from its tile groups (its deps).
struct Merge {
  int scene_index = 0, point_index = 0;
};
struct Report {
  int report_index = 0;
  // The table (or alias map) ids of each material it reads, R, G, B.
  std::vector<std::array<int, 3>> table_sets;
  // A report that renders scenes itself (convergence): each scene's index
  // in the job and its geometry artifact, one entry a scene even where two
  // scenes share one geometry.
  std::vector<std::pair<int, int>> scenes;
};

}  // namespace payload

// A node of the plan: an artifact with its key and the artifacts it needs
// (deps), and what it is, a payload of its kind's type.
struct Artifact {
  using Table = payload::Table;
  using Alias = payload::Alias;
  using Bvh = payload::Bvh;
  using TileGroup = payload::TileGroup;
  using Merge = payload::Merge;
  using Report = payload::Report;
  // In the order of ArtifactKind.
  using Payload = std::variant<Table, Alias, Bvh, TileGroup, Merge, Report>;

  int id = 0;
  std::string label;  // readable and unique, e.g. "tile vases/r40x40x80_spp64 #12"
  Hash128 key;
  std::vector<int> deps;
  Payload payload;

  ArtifactKind kind() const { return static_cast<ArtifactKind>(payload.index()); }
  // The payload if it is a T, else null.
  template <class T>
  const T* as() const { return std::get_if<T>(&payload); }
};
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<size_t>(ArtifactKind::tile), Artifact::Payload>,
                             Artifact::TileGroup> &&
              std::variant_size_v<Artifact::Payload> == static_cast<size_t>(ArtifactKind::report) + 1);

struct Plan {
  std::vector<SweepPoint> points;
  std::vector<Artifact> nodes;  // in dependency order: every dep has a smaller id
};

struct PlanOptions {
  std::string catalog_dir;
  int shard_index = 0, shard_count = 1;  // run tiles with index % count == index; count 1: all
};

Plan make_plan(const JobSpec& job, const PlanOptions& o);

// `nefbm plan --json`: {"nodes": [{id, kind, label, key, then what applies of
// material, channel, resolution, scene or report, sweep_point, tile and
// tiles}], "edges": [[from, to], ...]}, on one line.
std::string plan_json(const JobSpec& job, const Plan& plan);

// The per-channel resolutions material `material_id` is tabulated at for a
// sweep point: the point's own, else its entry in the job (by id, else the
// `all: true` entry), else 40x40x80.
ChannelResolutions resolution_for(const JobSpec& job, const SweepPoint& p, const std::string& material_id);

}  // namespace nefbm
