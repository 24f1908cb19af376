#pragma once
// Material files (spec section 6), read with yaml-cpp. A file that breaks a
// rule is refused with an InputError naming its path, field and line; nothing
// is computed from it beyond what the rules themselves need (A_j, see
// MaterialBounds).

#include <string>

#include "model/material.h"

namespace nefbm {

// Misspelt-looking unknown keys are reported in MaterialInfo::extra as kept
// keys and as warnings in `warnings` (file:line:col: field: message).
struct LoadedMaterial {
  Material material;
  std::vector<std::string> warnings;
};

LoadedMaterial load_material_file(const std::string& path);
LoadedMaterial parse_material(const std::string& yaml_text, const std::string& file_label);

}  // namespace nefbm
