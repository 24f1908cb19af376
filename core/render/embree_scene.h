#pragma once
// One scene's Embree geometry: every object and area light as triangles or
// Embree's native spheres, in one BVH built once and then shared read-only by
// all tiles. Embree errors are recorded by the device callback (never exit)
// and turned into exceptions after each build step.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "image/image.h"
#include "render/lights.h"
#include "render/scene.h"
#include "render/surface_material.h"

namespace nefbm {

struct EmbreeErrors;  // what Embree's error callback recorded

// What a hit geometry is: a surface with a material, or an area light.
struct GeometryInfo {
  int material = -1;  // index into the scene's materials; -1 for a light
  int light = -1;     // index into the scene's lights; -1 for a surface
  std::shared_ptr<const Image> texture;  // linear RGB, modulating the diffuse part
  double texture_scale = 1.0;
  bool sphere = false;
  Vec3 center;                   // spheres
  std::vector<Vec3> face_normals;  // triangles: unit geometric normal of each, Embree's orientation
  // Shading normals at each triangle's three corners (xyz, 9 floats a
  // triangle), interpolated across it; empty for flat shading.
  std::vector<float> corner_normals;
};

struct SurfaceHit {
  bool hit = false;
  double t = std::numeric_limits<double>::infinity();
  Vec3 p, ng, ns;  // both normals unit and facing the incoming ray's origin side
  const GeometryInfo* info = nullptr;
  Rgb texture{1, 1, 1};
};

class RenderScene {
 public:
  // object_materials[i] for spec.objects[i]; textures[i] null when untextured.
  RenderScene(const SceneSpec& spec, std::vector<std::shared_ptr<const SurfaceMaterial>> object_materials,
              std::vector<std::shared_ptr<const Image>> textures, std::shared_ptr<const Image> env_map);
  ~RenderScene();
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  SurfaceHit intersect(const Vec3& origin, const Vec3& dir, double tfar = std::numeric_limits<double>::infinity()) const;
  bool occluded(const Vec3& origin, const Vec3& dir, double tfar) const;

  const SceneSpec& spec() const { return spec_; }
  const std::vector<Light>& lights() const { return lights_; }
  const SurfaceMaterial& material(int i) const { return *materials_[i]; }
  size_t triangles() const { return triangles_; }
  // The Embree scene itself, for benchmarks that compare against bare Embree calls.
  RTCScene embree_handle() const { return scene_.get(); }
  // A length below which two points count as one (self-intersection offsets).
  double epsilon() const { return epsilon_; }

 private:
  unsigned attach_triangles(const std::vector<Vec3>& v, const std::vector<uint32_t>& idx, GeometryInfo info);
  unsigned attach_sphere(const Vec3& c, double r, GeometryInfo info);
  void check(const char* step) const;

  SceneSpec spec_;
  std::vector<std::shared_ptr<const SurfaceMaterial>> materials_;
  std::vector<Light> lights_;
  std::vector<GeometryInfo> geometry_;  // by Embree geometry id
  // Released by their owner, also when the constructor throws (a bad mesh):
  // the scene first, then the device (members are destroyed in reverse).
  std::unique_ptr<RTCDeviceTy, void (*)(RTCDevice)> device_{nullptr, rtcReleaseDevice};
  std::unique_ptr<RTCSceneTy, void (*)(RTCScene)> scene_{nullptr, rtcReleaseScene};
  size_t triangles_ = 0;
  double epsilon_ = 1e-4;
  std::unique_ptr<struct EmbreeErrors> errors_;
};

}  // namespace nefbm
