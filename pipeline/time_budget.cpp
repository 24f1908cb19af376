#include "time_budget.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>

#include "io/atomic_file.h"
#include "io/yaml_field.h"
#include "plan.h"
#include "render/scene_file.h"
#include "render/tile_renderer.h"
#include "scene_assembly.h"
#include "util/error.h"
#include "util/hash.h"

namespace nefbm {

namespace {

// Seconds for one sample of every pixel, from a 1 spp render of the whole image.
double seconds_per_spp(const SceneJob& sj, const BudgetOptions& o, const JobSpec& job) {
  AssemblyOptions ao;
  ao.catalog_dir = o.catalog_dir;
  ao.cache_dir = o.cache_dir;
  ao.alias_maps = needs_alias_maps(sj.sampling);
  ao.values = sj.values;
  ao.resolution_of = [&](const std::string& id) { return resolution_for(job, SweepPoint{}, id); };
  const AssembledScene a = assemble_scene(sj.spec, ao);
  const Camera camera(a.spec.camera, a.spec.image);
  RenderSettings s;
  s.strategy = sj.sampling;
  s.sampler = sj.sampler;
  s.variance = sj.variance;
  s.spp = 1;
  s.max_depth = sj.max_depth;
  s.seed = job.seed;
  const std::vector<TileRect> tiles = make_tiles(a.spec.image.width, a.spec.image.height, sj.tile);
  const auto t0 = std::chrono::steady_clock::now();
  TileRenderer(*a.scene, camera, s).render(tiles, [](RenderedTile&&) {});
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What a choice was made for: the job and scene files' bytes and those of
// the scene's meshes and images. A choice stored for other bytes (a budget
// edited, then the same run id run again) is not this run's.
Hash128 choice_key(const JobSpec& job, const SceneJob& sj) {
  Hasher h;
  const Hash128 scene = scene_content_hash(sj.spec);
  h.add(std::string_view("budget")).add(std::string_view(sj.name)).add(std::string_view(read_text_file(job.file)));
  h.add(scene.lo).add(scene.hi);
  return h.digest();
}

// A stored choice reads "<spp> <key> <checksum of both>\n", so that a damaged
// file (a byte flipped, cut short) is never taken for a choice.
std::string choice_text(int spp, const Hash128& key) {
  const std::string body = std::to_string(spp) + " " + key.hex();
  return body + " " + hash_bytes(body.data(), body.size()).hex() + "\n";
}

enum class Stored { none, damaged, other_inputs, chosen };
struct Choice {
  Stored state = Stored::none;
  int spp = 0;
};

Choice read_choice(const std::string& path, const Hash128& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  int spp = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), spp);
  const size_t digits = static_cast<size_t>(end - text.data());
  if (ec != std::errc() || spp <= 0 || text.size() < digits + 2 + 32) return {Stored::damaged, 0};
  const std::string stored_key = text.substr(digits + 1, 32);
  const std::string body = text.substr(0, digits + 1 + 32);
  if (text != body + " " + hash_bytes(body.data(), body.size()).hex() + "\n") return {Stored::damaged, 0};
  return {stored_key == key.hex() ? Stored::chosen : Stored::other_inputs, spp};
}

}  // namespace

void resolve_time_budgets(JobSpec& job, const BudgetOptions& o) {
  for (SceneJob& sj : job.scenes) {
    if (sj.time_budget_s <= 0.0) continue;
    if (o.run_dir.empty()) {
      sj.spp = 1;
      continue;
    }
    const std::string path = o.run_dir + "/budget/" + sj.name + ".spp";
    const Hash128 key = choice_key(job, sj);
    const Choice stored = read_choice(path, key);
    if (stored.state == Stored::chosen) {
      sj.spp = stored.spp;
      continue;
    }
    if (!o.calibrate) {
      // A merge: a choice lost or made for other inputs cannot be made
      // again, the shards rendered with it.
      if (stored.state == Stored::damaged)
        throw InputError({path, 0, 0}, "budget",
                         "damaged (bad checksum): the spp this run chose is lost; remove it and run every shard again");
      if (stored.state == Stored::other_inputs)
        throw InputError({path, 0, 0}, "budget",
                         "chosen for other contents of the job, scene or its files; run every shard again under a new --run-id");
      sj.spp = 1;
      continue;
    }
    if (stored.state != Stored::none) {
      // Chosen again: tiles rendered with the old choice are reused only if it comes out the same.
      std::cerr << "nefbm: " << path
                << (stored.state == Stored::damaged ? " is damaged (bad checksum)" : " was chosen for other inputs")
                << ": choosing the spp again\n";
      remove_file(path);
    }
    const double per_spp = seconds_per_spp(sj, o, job);
    const int spp = static_cast<int>(std::clamp(std::floor(sj.time_budget_s / std::max(per_spp, 1e-9)), 1.0, double(1 << 24)));
    // First writer wins: shards calibrating at once all use the stored value.
    try {
      write_file_once(path, choice_text(spp, key));
    } catch (const WriteError& e) {
      throw WriteError("cannot store the spp chosen for " + sj.name + " in " + path + ": " + e.what());
    }
    const Choice kept = read_choice(path, key);
    if (kept.state != Stored::chosen) throw std::runtime_error("the spp stored in " + path + " does not read back");
    sj.spp = kept.spp;
  }
}

}  // namespace nefbm
