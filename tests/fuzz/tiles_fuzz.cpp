// Tile cache entries: nefbm::read_tiles against the tiles of a small image.
// The first byte gives the image (width 1 + bits 0-2, height 1 + bits 3-5),
// the second the tile size (1 + bits 0-1); the rest is the payload, written
// with a valid header and checksum (write_checked_file, kind TILE) so the
// tile parsing itself is reached, or, when bit 7 of the second byte is set,
// written raw. A result it accepts must be the expected tiles, each with
// width x height pixels.

#include "fuzz_support.h"
#include "io/checked_file.h"
#include "render/film.h"
#include "tile_store.h"
#include "util/hash.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  static const std::string path = (nefbm_fuzz::scratch_dir() / "tiles.tile").string();
  const int width = 1 + (data[0] & 7), height = 1 + ((data[0] >> 3) & 7), tile = 1 + (data[1] & 3);
  const std::vector<nefbm::TileRect> expected = nefbm::make_tiles(width, height, tile);
  const std::string payload = nefbm_fuzz::bytes(data + 2, size - 2);
  if (data[1] & 0x80)
    nefbm_fuzz::write_file(path, payload);
  else
    nefbm::write_checked_file(path, "TILE", nefbm::kTileFormatVersion, payload,
                              nefbm::hash_bytes("tiles.tile", 10));  // a tile file's key is its name
  return nefbm_fuzz::guarded([&] {
    std::string problem;
    const auto tiles = nefbm::read_tiles(path, expected, &problem);
    if (!tiles) return;
    bool ok = tiles->size() == expected.size();
    for (size_t i = 0; ok && i < tiles->size(); ++i) {
      const nefbm::TileResult& t = (*tiles)[i];
      ok = t.rect.x0 == expected[i].x0 && t.rect.y0 == expected[i].y0 && t.rect.x1 == expected[i].x1 &&
           t.rect.y1 == expected[i].y1 &&
           t.pixels.size() == static_cast<size_t>(expected[i].width()) * expected[i].height();
    }
    if (!ok) {
      std::fprintf(stderr, "nefbm-fuzz: read_tiles accepted tiles that are not the expected ones\n");
      std::abort();
    }
  });
}
