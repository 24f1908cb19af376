#pragma once
// What the graph hands a report: its spec, the job, and the artifacts it
// depends on, already loaded. Reports read nothing else, so a report's cache
// key (the hash of its options and its inputs' keys) covers what it shows.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "job_spec.h"
#include "model/material.h"
#include "scene_assembly.h"
#include "table_cache.h"

namespace nefbm {

// One material's three channel tables at one set of resolutions; samplers
// are present when the report asked for alias maps.
struct MaterialTables {
  const Material* material = nullptr;
  std::string file;
  // What the report calls it, in its text and file names: the material's id,
  // or <id>-<8 hex digits of the file's bytes' hash> where another material
  // file of the report has the same id.
  std::string name;
  std::array<TableArtifact, 3> channels;  // R, G, B
};

// A finished render of the run: its image and render.json.
struct RenderInput {
  const SceneJob* scene = nullptr;
  std::string point;       // the sweep point's name, "" without a sweep
  std::string resolution;  // the sweep point's resolution, "" when it sets none
  int spp = 0;
  std::string image_exr, preview_png, stats_json;
};

// A scene ready to render (its geometry, tables and alias maps).
struct SceneInput {
  const SceneJob* job = nullptr;
  std::shared_ptr<const AssembledScene> scene;
  Hash128 key;  // of its geometry artifact (scene file, tables, alias maps)
};

struct ReportContext {
  const JobSpec* job = nullptr;
  const ReportSpec* spec = nullptr;
  std::vector<MaterialTables> materials;  // in the order the plan listed them
  std::vector<RenderInput> renders;
  std::vector<SceneInput> scenes;
  std::string run_dir;    // the run folder, for paths relative to it
  std::string cache_dir;  // for what a report caches on its own (convergence references)
  std::string catalog_dir;
};

// Writes the report into `dir` (its files and summary.json). Throws on
// failure; the graph records it against the report's artifact.
void write_report(const ReportContext& ctx, const std::string& dir);

}  // namespace nefbm
