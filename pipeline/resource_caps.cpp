#include "resource_caps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <variant>

#include "render/film.h"
#include "reports/convergence_report.h"
#include "sampling/table_sampler.h"
#include "tables/brdf_table.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm {

namespace {
// The environment variable `name` as a finite number > 0; `fallback` when it
// is unset or empty. Anything else is bad input, not silently the default.
double env_number(const char* name, double fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  const std::optional<double> read = parse_number(v);  // as a job spec reads a number
  const double x = read ? *read : 0.0;
  if (!(x > 0.0 && std::isfinite(x)))
    throw InputError({"<environment>", 0, 0}, name, std::string("expected a number > 0, got '") + v + "'");
  return x;
}

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / (1ull << 30));
  return buf;
}
}  // namespace

ResourceCaps ResourceCaps::from_environment() {
  ResourceCaps c;
  c.max_memory_bytes = env_number("NEFBM_MAX_MEMORY_GB", c.max_memory_bytes / (1ull << 30)) * (1ull << 30);
  c.max_samples = env_number("NEFBM_MAX_SAMPLES", c.max_samples);
  return c;
}

double table_bytes(const Resolution& r, bool with_alias) {
  return static_cast<double>(BrdfTable::bytes_for(r) + (with_alias ? TableSampler::bytes_for(r) : 0));
}

double film_bytes(int width, int height) {
  // The film's statistics, the EXR's float layers (14 channels) and the preview.
  return static_cast<double>(width) * height * (sizeof(PixelStats) + 14 * 4 + 12 * 4);
}

namespace {
// Triangles of an OBJ's faces (an n-gon is n - 2), counted from its lines;
// 0 for a file that cannot be read (the loader says why, later).
double obj_triangles(const std::string& path) {
  std::ifstream in(path);
  double triangles = 0.0;
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2 || line[0] != 'f' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream words(line.substr(2));
    int corners = 0;
    for (std::string w; words >> w && w[0] != '#';) ++corners;
    triangles += std::max(0, corners - 2);
  }
  return triangles;
}

struct PrimitiveCount {
  double operator()(const SphereObject&) const { return 1.0; }
  double operator()(const MeshObject& m) const { return obj_triangles(m.file); }
  double operator()(const LatheObject& l) const {
    return 2.0 * l.segments * static_cast<double>(l.profile.size() - 1);
  }
  double operator()(const BoxObject&) const { return 12.0; }
  double operator()(const QuadObject&) const { return 2.0; }
};
}  // namespace

double geometry_bytes(const SceneSpec& scene) {
  double primitives = 0.0;
  for (const ObjectSpec& o : scene.objects) primitives += std::visit(PrimitiveCount{}, o.shape);
  return primitives * kBytesPerPrimitive;
}

ResourceEstimate estimate_table(const Resolution& r) {
  ResourceEstimate e;
  e.memory_bytes = table_bytes(r, true);
  e.largest = "the " + r.str() + " table and its alias maps";
  return e;
}

ResourceEstimate estimate_job(const JobSpec& job, const Plan& plan, int threads) {
  ResourceEstimate e;
  double largest = 0.0;
  for (const Artifact& a : plan.nodes) {
    double bytes = 0.0;
    if (const auto* t = a.as<Artifact::Table>()) {
      bytes = table_bytes(t->resolution, false);
    } else if (const auto* al = a.as<Artifact::Alias>()) {
      bytes = table_bytes(al->resolution, true) - table_bytes(al->resolution, false);
    } else if (const auto* bvh = a.as<Artifact::Bvh>()) {
      // Every scene's geometry may be held at once (a run keeps each until its tiles are done).
      bytes = geometry_bytes(job.scenes[bvh->scene_index].spec);
    } else if (const auto* t = a.as<Artifact::TileGroup>()) {
      const SceneJob& s = job.scenes[t->scene_index];
      const SweepPoint& p = plan.points[t->point_index];
      for (const TileRect& r : t->rects) e.samples += static_cast<double>(r.width()) * r.height() * (p.spp > 0 ? p.spp : s.spp);
    } else if (const auto* rep = a.as<Artifact::Report>(); rep && job.reports[rep->report_index].kind == "convergence") {
      // Each strategy under each sampler renders up to max_spp, and the reference its spp (a
      // furnace's reference is analytic and renders nothing).
      const ReportSpec& r = job.reports[rep->report_index];
      for (const auto& [scene, bvh] : rep->scenes) {
        const SceneJob& s = job.scenes[scene];
        const int ref = furnace_light(s.spec) ? 0 : convergence_reference_spp(r, s);
        e.samples += static_cast<double>(s.spec.image.width) * s.spec.image.height *
                     (static_cast<double>(r.max_spp) * static_cast<double>(r.strategies.size() * r.samplers.size()) + ref);
      }
    }
    e.memory_bytes += bytes;
    if (bytes > largest) largest = bytes, e.largest = a.label;
  }
  // Merges hold a film each; at most `threads` run at once.
  std::vector<double> films;
  for (const Artifact& a : plan.nodes)
    if (const auto* m = a.as<Artifact::Merge>()) {
      const ImageSpec& im = job.scenes[m->scene_index].spec.image;
      films.push_back(film_bytes(im.width, im.height));
      if (films.back() > largest) largest = films.back(), e.largest = "the image of " + a.label.substr(6);
    }
  std::sort(films.rbegin(), films.rend());
  const size_t concurrent = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
  for (size_t i = 0; i < films.size() && i < concurrent; ++i) e.memory_bytes += films[i];
  return e;
}

ResourceEstimate estimate_render(const SceneSpec& scene, const Resolution& table, int materials, int spp, bool alias) {
  ResourceEstimate e;
  const double tables = 3.0 * materials * table_bytes(table, alias), film = film_bytes(scene.image.width, scene.image.height);
  const double geometry = geometry_bytes(scene);
  e.memory_bytes = tables + film + geometry;
  e.largest = geometry > std::max(film, tables) ? "the geometry" : film > tables ? "the image" : "the tables";
  e.samples = static_cast<double>(scene.image.width) * scene.image.height * spp;
  return e;
}

void check_caps(const ResourceEstimate& e, const ResourceCaps& caps, const FileLocation& where, const std::string& what) {
  if (e.memory_bytes > caps.max_memory_bytes)
    throw InputError(where, what,
                     "needs an estimated " + gib(e.memory_bytes) + " of memory (most for " + e.largest + "), over the cap of " +
                         gib(caps.max_memory_bytes) + " (NEFBM_MAX_MEMORY_GB)");
  if (e.samples > caps.max_samples) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "would trace an estimated %.3g samples, over the cap of %.3g (NEFBM_MAX_SAMPLES)",
                  e.samples, caps.max_samples);
    throw InputError(where, what, buf);
  }
}

}  // namespace nefbm
