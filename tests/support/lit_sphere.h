#pragma once
// A unit sphere of one material at the origin under a uniform sky and a quad
// light, seen from -y: noisy enough that a tile's error falls with spp.

#include <memory>

#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/surface_material.h"

namespace nefbm::test {

struct LitSphere {
  SceneSpec spec;
  std::unique_ptr<RenderScene> scene;
  std::unique_ptr<Camera> camera;
  LitSphere(std::shared_ptr<const SurfaceMaterial> material, ImageSpec image) {
    spec.camera.position = {0, -4, 0};
    spec.camera.look_at = {0, 0, 0};
    spec.camera.fov_deg = 30;
    spec.image = image;
    spec.lights.push_back(EnvironmentLight{});
    spec.lights.push_back(QuadLight{{-1, -3, 2}, {2, 0, 0}, {0, 1, -0.2}, {5, 5, 5}});
    ObjectSpec o;
    o.shape = SphereObject{{0, 0, 0}, 1.0};
    spec.objects.push_back(o);
    scene = std::make_unique<RenderScene>(spec, std::vector<std::shared_ptr<const SurfaceMaterial>>{std::move(material)},
                                          std::vector<std::shared_ptr<const Image>>{nullptr}, nullptr);
    camera = std::make_unique<Camera>(spec.camera, spec.image);
  }
};

}  // namespace nefbm::test
