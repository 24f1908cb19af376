#include "time_budget.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include <tbb/parallel_for.h>

#include "io/atomic_file.h"
#include "plan.h"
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
  ao.resolution_of = [&](const std::string& id) { return resolution_for(job, SweepPoint{}, id); };
  const AssembledScene a = assemble_scene(sj.spec, ao);
  const Camera camera(a.spec.camera, a.spec.image);
  RenderSettings s;
  s.strategy = sj.sampling;
  s.spp = 1;
  s.max_depth = sj.max_depth;
  s.seed = job.seed;
  const std::vector<TileRect> tiles = make_tiles(a.spec.image.width, a.spec.image.height, sj.tile);
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(size_t{0}, tiles.size(), [&](size_t i) { render_tile(*a.scene, camera, s, tiles[i]); });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A stored choice reads "<spp> <checksum of its digits>\n", so that a damaged
// file (a byte flipped, cut short) is never taken for a choice.
std::string choice_text(int spp) {
  const std::string digits = std::to_string(spp);
  return digits + " " + hash_bytes(digits.data(), digits.size()).hex() + "\n";
}

// The stored spp; 0 when there is none, -1 when the file is damaged.
int read_choice(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  int spp = 0;
  std::from_chars(text.data(), text.data() + text.size(), spp);
  return spp > 0 && text == choice_text(spp) ? spp : -1;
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
    const int stored = read_choice(path);
    if (stored > 0) {
      sj.spp = stored;
      continue;
    }
    if (!o.calibrate) {
      // A merge: a choice lost to damage cannot be made again, the shards rendered with it.
      if (stored < 0)
        throw InputError({path, 0, 0}, "budget",
                         "damaged (bad checksum): the spp this run chose is lost; remove it and run every shard again");
      sj.spp = 1;
      continue;
    }
    if (stored < 0) {
      // Chosen again: tiles rendered with the lost choice are reused only if it comes out the same.
      std::cerr << "nefbm: " << path << " is damaged (bad checksum): choosing the spp again\n";
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
    const double per_spp = seconds_per_spp(sj, o, job);
    const int spp = static_cast<int>(std::clamp(std::floor(sj.time_budget_s / std::max(per_spp, 1e-9)), 1.0, double(1 << 24)));
    // First writer wins: shards calibrating at once all use the stored value.
    // The temporary is named by host and pid (shards on two machines may share
    // a pid), so a killed writer's is swept like any other.
    const std::string tmp = temporary_name(path);
    const std::string what = "cannot store the spp chosen for " + sj.name + " in " + path + ": ";
    try {
      write_file_atomically(tmp, choice_text(spp));
    } catch (const WriteError& e) {
      throw WriteError(what + e.what());
    }
    if (::link(tmp.c_str(), path.c_str()) != 0 && errno != EEXIST) {
      const int err = errno;
      throw WriteError(what + std::strerror(err));
    }
    std::filesystem::remove(tmp);
    sj.spp = read_choice(path);
    if (sj.spp <= 0) throw std::runtime_error("the spp stored in " + path + " does not read back");
  }
}

}  // namespace nefbm
