#pragma once
// Up-front estimates of what a render or a job will hold in memory and how
// many samples it will trace, checked against caps before any work: a request
// over a cap is refused with its estimate (exit status 2), never left to die
// of memory exhaustion at 3 a.m.

#include <string>

#include "plan.h"

namespace nefbm {

struct ResourceCaps {
  double max_memory_bytes = 16.0 * (1ull << 30);  // NEFBM_MAX_MEMORY_GB overrides
  double max_samples = 1e12;                        // NEFBM_MAX_SAMPLES overrides
  static ResourceCaps from_environment();
};

struct ResourceEstimate {
  double memory_bytes = 0.0;
  double samples = 0.0;
  std::string largest;  // what holds the most memory, for the message
};

// Bytes of one table and its alias maps at a resolution.
double table_bytes(const Resolution& r, bool with_alias);
// Bytes of a film of w x h pixels and its output buffers.
double film_bytes(int width, int height);
// Bytes of a scene's assembled geometry: its triangles (a lathe's two a quad,
// a mesh's counted in its OBJ's faces, boxes and quads) and spheres, at
// kBytesPerPrimitive each (vertices, indices, shading normals and the BVH).
double geometry_bytes(const SceneSpec& scene);
// Measured: 20 lathes of 2^22 quads (1.68e8 triangles) held 28 GB, 167 bytes
// a triangle; rounded up.
inline constexpr double kBytesPerPrimitive = 200.0;

// One table with its alias maps at a resolution.
ResourceEstimate estimate_table(const Resolution& r);
ResourceEstimate estimate_job(const JobSpec& job, const Plan& plan, int threads);
ResourceEstimate estimate_render(const SceneSpec& scene, const Resolution& table, int materials, int spp, bool alias);

// Throws InputError (field `what`) when the estimate exceeds a cap.
void check_caps(const ResourceEstimate& e, const ResourceCaps& caps, const FileLocation& where, const std::string& what);

}  // namespace nefbm
