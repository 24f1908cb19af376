#pragma once
// Scene files (configs/scenes/README.md), read with yaml-cpp into a SceneSpec.
// A file that breaks a rule is refused with an InputError naming its path,
// dotted field, line and column. Material files, meshes, textures and
// environment maps are resolved against the scene file's folder and must
// exist; the spec holds the resolved paths (absolute, or relative to the
// working directory when the scene's path is).

#include <string>
#include <vector>

#include "render/scene.h"
#include "util/hash.h"

namespace nefbm {

// Reads and parses a file; an unreadable file is an InputError naming it.
SceneSpec load_scene_file(const std::string& path);
// path: where the text came from, for messages, SceneSpec::file and ::name, and
// for resolving the relative paths inside it.
SceneSpec parse_scene(const std::string& yaml_text, const std::string& path);

// The files a scene reads besides its YAML and its materials (OBJ meshes,
// textures, the environment map), resolved, in the order the spec names
// them: what a rendering depends on beyond the scene's own bytes.
std::vector<std::string> scene_input_files(const SceneSpec& spec);

// A hash of the bytes of the scene file (spec.file) and of every file
// scene_input_files() names: what a rendering depends on besides its
// materials and settings.
Hash128 scene_content_hash(const SceneSpec& spec);

}  // namespace nefbm
