#pragma once
// Turns a scene file into a renderable scene: each object's material resolved
// (catalog id, material file or Lambertian), tabulated per RGB channel through
// the cache, with alias maps only when the strategy samples the BRDF; textures
// and the environment map read. Identical materials are built once.

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "render/embree_scene.h"
#include "render/integrator.h"
#include "job_spec.h"
#include "table_cache.h"

namespace nefbm {

struct AssemblyOptions {
  std::string catalog_dir;
  std::string cache_dir;  // "" disables the cache
  // The per-channel table resolutions of a material, by its id.
  std::function<ChannelResolutions(const std::string& material_id)> resolution_of;
  bool alias_maps = true;  // build alias maps (a strategy that samples the BRDF needs them)
};

struct AssembledScene {
  SceneSpec spec;
  std::unique_ptr<RenderScene> scene;
  std::vector<std::string> material_names;  // per object: "0221 Red Dirt", "lambert [..]"
  double table_seconds = 0.0;               // building tables and alias maps
  int tables_built = 0, tables_cached = 0;
};

// Reads every file the scene names besides its YAML (textures, the
// environment map, OBJ meshes) and checks it as assemble_scene will: an
// InputError at the file for a bad one, so that a job refuses it before any
// work. A file (a mesh: with its transform) already in checked_files is
// skipped; each one read is added.
void check_scene_files(const SceneSpec& spec, std::set<std::string>& checked_files);

// spec: as load_scene_file read it (a job may have replaced its materials).
AssembledScene assemble_scene(const SceneSpec& spec, const AssemblyOptions& o);

}  // namespace nefbm
