#pragma once
// Content-addressed tables and alias maps under <results>/cache/. A table's
// key covers the material file's bytes, the channel's spectral weights, the
// resolution, the format version and the build's identity; its alias maps' key covers the table's
// key and the alias format version. A cached file is checked (header, size,
// checksum, extents) and a corrupt one rebuilt, never trusted. Writers are
// atomic (write, then rename), so concurrent processes may share a cache.

#include <memory>
#include <string>

#include "sampling/table_sampler.h"
#include "tables/brdf_table.h"
#include "util/hash.h"

namespace nefbm {

struct TableArtifact {
  std::shared_ptr<const BrdfTable> table;
  std::shared_ptr<const TableSampler> sampler;  // null unless asked for
  bool table_cached = false;
  bool alias_cached = false;
  double build_seconds = 0.0;  // wall time spent building (0 when all came from the cache)
  std::string table_path, alias_path;
  std::string notes;           // e.g. "corrupt cache entry rebuilt: bad checksum"
};

class TableCache {
 public:
  // dir: the cache folder (e.g. results/cache); "" disables caching.
  explicit TableCache(std::string dir) : dir_(std::move(dir)) {}

  static Hash128 table_key(const Material& m, const Channel& channel, Resolution res);
  static Hash128 alias_key(const Hash128& table_key);

  TableArtifact get(const Material& m, const Channel& channel, Resolution res, bool with_sampler) const;

  // Where the file of kind "table" or "alias" with this key is (or would be).
  std::string path_for(const std::string& kind, const Hash128& key) const;

 private:
  std::string dir_;
};

}  // namespace nefbm
