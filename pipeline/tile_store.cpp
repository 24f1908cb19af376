#include "tile_store.h"

#include <cstring>
#include <filesystem>

#include "io/checked_file.h"

namespace nefbm {

namespace {
template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(const std::string& in, size_t& pos, T& v) {
  if (pos + sizeof v > in.size()) return false;
  std::memcpy(&v, in.data() + pos, sizeof v);
  pos += sizeof v;
  return true;
}
}  // namespace

std::string tile_path(const std::string& cache_dir, const Hash128& key) {
  return cache_dir + "/tile/" + key.hex() + ".tile";
}

std::string tile_convergence_path(const std::string& tile_path) {
  return tile_path.substr(0, tile_path.size() - std::string(".tile").size()) + ".json";
}

namespace {
// The counters' fields in file order.
std::vector<uint64_t*> integer_counters(RenderCounters& c) {
  std::vector<uint64_t*> v{&c.samples, &c.camera_rays, &c.extension_rays, &c.shadow_rays, &c.nonfinite, &c.clamped};
  for (BounceEnergy& b : c.bounces) v.push_back(&b.vertices);
  return v;
}
std::vector<double*> real_counters(RenderCounters& c) {
  std::vector<double*> v{&c.max_luminance};
  for (BounceEnergy& b : c.bounces) {
    v.push_back(&b.arriving);
    v.push_back(&b.sent);
  }
  return v;
}

void put_tile(std::string& out, const TileResult& t) {
  for (int v : {t.rect.x0, t.rect.y0, t.rect.x1, t.rect.y1}) put(out, static_cast<int32_t>(v));
  RenderCounters c = t.counters;
  for (const uint64_t* v : integer_counters(c)) put(out, *v);
  for (const double* v : real_counters(c)) put(out, *v);
  for (const PixelStats& p : t.pixels) {
    for (double v : p.mean) put(out, v);
    for (double v : p.m2) put(out, v);
    put(out, p.count);
    put(out, p.max_luminance);
    for (double v : p.albedo) put(out, v);
    for (double v : {p.normal.x, p.normal.y, p.normal.z, p.depth}) put(out, v);
    put(out, p.hits);
    put(out, p.replicates);
  }
}

std::optional<TileResult> get_tile(const std::string& in, size_t& pos, const TileRect& expected, std::string* problem) {
  TileResult t;
  int32_t rect[4];
  for (int32_t& v : rect)
    if (!get(in, pos, v)) {
      if (problem) *problem = "truncated";
      return std::nullopt;
    }
  t.rect = {rect[0], rect[1], rect[2], rect[3]};
  if (t.rect.x0 != expected.x0 || t.rect.y0 != expected.y0 || t.rect.x1 != expected.x1 || t.rect.y1 != expected.y1) {
    if (problem) *problem = "wrong tile rectangle";
    return std::nullopt;
  }
  bool counters_ok = true;
  for (uint64_t* v : integer_counters(t.counters)) counters_ok = counters_ok && get(in, pos, *v);
  for (double* v : real_counters(t.counters)) counters_ok = counters_ok && get(in, pos, *v);
  if (!counters_ok) {
    if (problem) *problem = "truncated";
    return std::nullopt;
  }
  t.pixels.resize(static_cast<size_t>(t.rect.width()) * t.rect.height());
  for (PixelStats& p : t.pixels) {
    bool ok = true;
    for (double& v : p.mean) ok = ok && get(in, pos, v);
    for (double& v : p.m2) ok = ok && get(in, pos, v);
    ok = ok && get(in, pos, p.count);
    ok = ok && get(in, pos, p.max_luminance);
    for (double& v : p.albedo) ok = ok && get(in, pos, v);
    for (double* v : {&p.normal.x, &p.normal.y, &p.normal.z, &p.depth}) ok = ok && get(in, pos, *v);
    ok = ok && get(in, pos, p.hits);
    ok = ok && get(in, pos, p.replicates);
    if (!ok) {
      if (problem) *problem = "truncated pixels";
      return std::nullopt;
    }
  }
  return t;
}
}  // namespace

namespace {
Hash128 name_key(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  return hash_bytes(name.data(), name.size());
}
}  // namespace

void write_tiles(const std::string& path, const std::vector<TileResult>& tiles) {
  std::string out;
  put(out, static_cast<uint32_t>(tiles.size()));
  for (const TileResult& t : tiles) put_tile(out, t);
  write_checked_file(path, "TILE", kTileFormatVersion, out, name_key(path));
}

std::optional<std::vector<TileResult>> read_tiles(const std::string& path, const std::vector<TileRect>& expected,
                                                  std::string* problem) {
  const CheckedRead r = read_checked_file(path, "TILE", kTileFormatVersion, name_key(path));
  if (!r.payload) {
    if (problem) *problem = r.problem;
    return std::nullopt;
  }
  const std::string& in = *r.payload;
  size_t pos = 0;
  uint32_t count = 0;
  if (!get(in, pos, count) || count != expected.size()) {
    if (problem) *problem = "wrong number of tiles";
    return std::nullopt;
  }
  std::vector<TileResult> tiles;
  for (const TileRect& e : expected) {
    auto t = get_tile(in, pos, e, problem);
    if (!t) return std::nullopt;
    tiles.push_back(std::move(*t));
  }
  if (pos != in.size()) {
    if (problem) *problem = "wrong size";
    return std::nullopt;
  }
  return tiles;
}

}  // namespace nefbm
