#pragma once
// Material files (spec section 6), read with yaml-cpp. A file that breaks a
// rule is refused with an InputError naming its path, field and line; nothing
// is computed from it beyond what the rules themselves need (A_j, see
// MaterialBounds).

#include <string>

#include "model/material.h"

namespace nefbm {

class YamlField;

// A catalog id as written at `f` (a material file's id, or a job's or a
// scene's reference to one), refused at `f` unless it is a quoted string (a
// plain 0221 is a number to YAML and loses its leading zeros; `key` is the
// key the hint shows, if any) and a plain name, since output folders are named after
// it (<scene>-<id>): not empty, no '/' or control character, not "." or "..".
std::string catalog_id(const YamlField& f, const std::string& key);

// Misspelt-looking unknown keys are reported in MaterialInfo::extra as kept
// keys and as warnings in `warnings` (file:line:col: field: message).
struct LoadedMaterial {
  Material material;
  std::vector<std::string> warnings;
};

LoadedMaterial load_material_file(const std::string& path);
LoadedMaterial parse_material(const std::string& yaml_text, const std::string& file_label);

}  // namespace nefbm
