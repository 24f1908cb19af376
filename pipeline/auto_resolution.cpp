#include "auto_resolution.h"

#include "catalog.h"
#include "io/material_file.h"
#include "text_format.h"
#include "table_cache.h"
#include "tables/table_error.h"

namespace nefbm {

std::vector<std::string> resolve_auto_resolutions(JobSpec& job, const std::string& catalog_dir,
                                                  const std::string& cache_dir) {
  const std::vector<Resolution> ladder{{10, 10, 20}, {20, 20, 40}, {40, 40, 80}, {80, 80, 160}};
  const Catalog& catalog = shared_catalog(catalog_dir);
  // The (id, material file) pairs an auto selection covers: its own, or
  // (all: true) every catalog material not given its own entry.
  std::vector<std::pair<std::string, std::string>> ids;
  for (const MaterialSelection& m : job.materials) {
    if (!m.auto_resolution) continue;
    if (!m.all) {
      ids.emplace_back(m.id, m.file.empty() ? catalog.find(m.id, m.where, "materials.id").path : m.file);
      continue;
    }
    for (const CatalogEntry& e : catalog.entries()) {
      bool own = false;
      for (const MaterialSelection& o : job.materials) own = own || (!o.all && o.id == e.id);
      if (!own) ids.emplace_back(e.id, e.path);
    }
  }
  std::vector<std::string> lines;
  for (const auto& [id, path] : ids) {
    const LoadedMaterial lm = load_material_file(path);
    ChannelResolutions chosen;
    std::string line = id + ":";
    for (int c = 0; c < 3; ++c) {
      const Channel& ch = default_channels()[c];
      const ReferenceWeights w = lm.material.weights_for(ch);
      double err = 0.0;
      for (const Resolution& r : ladder) {
        chosen[c] = r;
        err = max_albedo_error(lm.material, w, *TableCache(cache_dir).get(lm.material, ch, r, false).table,
                               kAutoResolutionMaxTheta);
        if (err <= kAutoResolutionTarget) break;
      }
      line += format(" %s %s (albedo error %.2g%s)", ch.name.c_str(), chosen[c].str().c_str(), err,
                     err <= kAutoResolutionTarget ? "" : ", target not met at the finest");
    }
    job.auto_resolutions[id] = chosen;
    lines.push_back(line);
  }
  return lines;
}

}  // namespace nefbm
