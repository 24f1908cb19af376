#pragma once
// Rendered tiles as content-addressed cache entries: a finished tile is
// written atomically under <cache>/tile/<key>.tile the moment it is done, so a
// run that is interrupted (SIGINT, SIGTERM, kill -9) resumes from its finished
// tiles and a rerun of an unchanged job renders nothing. A corrupt entry is
// reported and rendered again, never trusted.

#include <optional>
#include <string>
#include <vector>

#include "render/integrator.h"
#include "util/hash.h"

namespace nefbm {

// Raised whenever a tile file's layout changes.
inline constexpr uint32_t kTileFormatVersion = 4;
// Part of every tile's key: raised whenever the renderer's code draws other
// bits from the same inputs (a sampler's or a light's arithmetic), so that a
// cache never mixes tiles of two versions in one image (tables and alias maps
// carry their own format versions). The key also holds the build's identity
// (build_identity.h), so a code change nobody bumped this for renders anew.
inline constexpr uint32_t kRenderVersion = 7;

std::string tile_path(const std::string& cache_dir, const Hash128& key);
// Beside an error-targeted tile group's checkpoint: each tile's convergence
// (spp reached, mean, variance, relative error, why it stopped) as JSON.
std::string tile_convergence_path(const std::string& tile_path);
// A group of tiles in one file. Its header carries the file's name (which is
// its key, tile_path()) as its key: a tile group copied over another's name is
// a miss, rendered again (io/checked_file.h).
void write_tiles(const std::string& path, const std::vector<TileResult>& tiles);
// nullopt when missing, corrupt or not the expected tiles; `problem` says which.
std::optional<std::vector<TileResult>> read_tiles(const std::string& path, const std::vector<TileRect>& expected,
                                                  std::string* problem = nullptr);

}  // namespace nefbm
