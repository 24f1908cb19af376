#pragma once
// What each kind of artifact's graph node does, one named body a kind, as
// oneTBB's flow-graph examples write them: a functor holding what it needs,
// called with an artifact of the plan, its payload and its record, which it
// fills (status, outputs). A body throws on failure; the graph records it.
// Nothing here knows of the graph: called in plan order, the bodies run a
// plan by themselves (tests do).

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/material_file.h"
#include "plan.h"
#include "scene_assembly.h"

namespace nefbm {

enum class ArtifactStatus { pending, done, cached, failed, skipped };
const char* status_name(ArtifactStatus s);

struct ArtifactRecord {
  ArtifactStatus status = ArtifactStatus::pending;
  double seconds = 0.0;
  std::string error;
  std::vector<std::string> outputs;
};

// What the bodies of one run hand each other in memory: each material file
// loaded once, and the scene each geometry artifact assembled. Thread-safe.
class RunState {
 public:
  const LoadedMaterial& material(const std::string& file);
  void put_scene(int bvh_id, std::shared_ptr<const AssembledScene> scene);
  // Throws std::out_of_range when that geometry was not assembled.
  std::shared_ptr<const AssembledScene> scene(int bvh_id) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, LoadedMaterial> materials_;
  std::map<int, std::shared_ptr<const AssembledScene>> scenes_;
};

// What every body of a run reads: the job, its plan, where files go.
struct RunContext {
  const JobSpec* job = nullptr;
  const Plan* plan = nullptr;
  std::string run_dir;    // <results>/<job>/<run-id>
  std::string cache_dir;  // <results>/cache
  std::string catalog_dir;
  RunState* state = nullptr;
};

// Where a report's files are cached, by its key.
std::string report_cache_dir(const std::string& cache_dir, const Hash128& key);

// A table through the cache (built, or found there).
struct TableBuilder {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Table& t, ArtifactRecord& rec) const;
};

// A table's alias maps through the cache.
struct AliasBuilder {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Alias& t, ArtifactRecord& rec) const;
};

// A scene assembled (materials to tables, Embree geometry), kept in the
// run's state for the tiles and reports that render it.
struct GeometryBuilder {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Bvh& b, ArtifactRecord& rec) const;
};

// A tile group rendered (render/tile_renderer.h) and checkpointed in the
// tile store; a group already there is only listed. Error-targeted scenes
// also write each tile's convergence beside the checkpoint.
struct TileGroupRenderer {
  const RunContext* run;
  // false (a sharded run's merge): a group missing from the store fails
  // instead of being rendered.
  bool render_missing = true;
  void operator()(const Artifact& a, const Artifact::TileGroup& t, ArtifactRecord& rec) const;
};

// A scene's image at one sweep point from its tile groups in the store:
// image.exr (exr_header), preview.png, render.json and, error-targeted,
// tiles.json, under <run>/<scene>[/<point>]/.
struct ImageMerger {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Merge& m, ArtifactRecord& rec) const;
};

// A report written into the cache, sealed, and copied into
// <run>/reports/<kind>/.
struct ReportWriter {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Report& r, ArtifactRecord& rec) const;
};

// An artifact nothing this run computes needs (everything downstream of it is
// in the cache): status cached, its cached file listed where it has one, a
// report's files copied into the run.
struct CachedArtifact {
  const RunContext* run;
  void operator()(const Artifact& a, const Artifact::Payload& p, ArtifactRecord& rec) const;
};

// The image a merge artifact writes: <run>/<scene>[/<point>]/image.exr.
std::string image_path(const RunContext& run, const Artifact::Merge& m);

}  // namespace nefbm
