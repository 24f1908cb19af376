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
  // model: tabulated materials evaluate the model itself, their tables only sample.
  BrdfValues values = BrdfValues::table;
};

struct AssembledScene {
  SceneSpec spec;
  std::unique_ptr<RenderScene> scene;
  std::vector<std::string> material_names;  // per object, as material_labels() gives them
  double table_seconds = 0.0;               // building tables and alias maps
  int tables_built = 0, tables_cached = 0;
  int material_files_read = 0;  // each read computes its references' DHR: once a material, not once an object
};

// How an image's metadata names each object's material and its tables:
// "0221 Red Dirt at 40x40x80" ("at R 20x20x40, G 20x20x40, B 32x32x64" when
// the channels differ), "lambert [0.5, 0.5, 0.5]". Reads each material file.
std::vector<std::string> material_labels(const SceneSpec& spec, const AssemblyOptions& o);
// The labels once each, in order, joined by "; ": the nefbm.materials header.
std::string materials_header(const std::vector<std::string>& labels);

// Reads every file the scene names besides its YAML (textures, the
// environment map, OBJ meshes) and checks it as assemble_scene will: an
// InputError at the file for a bad one, so that a job refuses it before any
// work. A file (a mesh: with its transform) already in checked_files is
// skipped; each one read is added.
void check_scene_files(const SceneSpec& spec, std::set<std::string>& checked_files);

// spec: as load_scene_file read it (a job may have replaced its materials).
AssembledScene assemble_scene(const SceneSpec& spec, const AssemblyOptions& o);

}  // namespace nefbm
