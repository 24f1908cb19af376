#include "render/embree_scene.h"

#include <cmath>

#include <gtest/gtest.h>

namespace nefbm {

namespace {

SceneSpec scene_with(ShapeSpec shape) {
  SceneSpec s;
  s.name = "test";
  ObjectSpec o;
  o.shape = std::move(shape);
  s.objects.push_back(o);
  return s;
}

RenderScene build(const SceneSpec& s) {
  std::vector<std::shared_ptr<const SurfaceMaterial>> mats(s.objects.size(), std::make_shared<const LambertMaterial>(Rgb{0.5, 0.5, 0.5}));
  return RenderScene(s, mats, std::vector<std::shared_ptr<const Image>>(mats.size()), nullptr);
}

}  // namespace

TEST(EmbreeScene, TriangleNormalsAreUnitAndFaceTheRay) {
  // A tilted quad, so that no normal component is trivially 0 or 1.
  const Vec3 eu{2, 0, 0.5}, ev{0, 2, -0.3};
  const RenderScene scene = build(scene_with(QuadObject{{-1, -1, 0}, eu, ev}));
  const Vec3 n = normalize(cross(eu, ev));
  for (double side : {1.0, -1.0}) {
    for (double x : {-0.5, 0.3}) {
      const Vec3 o{x, 0.2, 3.0 * side};
      const SurfaceHit h = scene.intersect(o, normalize(Vec3{0.05, -0.1, -side}));
      ASSERT_TRUE(h.hit);
      EXPECT_NEAR(length(h.ng), 1.0, 1e-15);
      EXPECT_NEAR(std::fabs(dot(h.ng, n)), 1.0, 1e-7);  // float vertices
      EXPECT_GT(dot(h.ng, o - h.p), 0.0) << "two-sided: the normal faces the ray's origin";
      EXPECT_EQ(h.ns.x, h.ng.x);  // flat: the shading normal is the geometric one
      EXPECT_EQ(h.ns.y, h.ng.y);
      EXPECT_EQ(h.ns.z, h.ng.z);
    }
  }
}

TEST(EmbreeScene, QuadLightKeepsItsOutwardNormalFromBothSides) {
  SceneSpec s;
  s.name = "light";
  s.lights.push_back(QuadLight{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {1, 1, 1}});
  const RenderScene scene(s, {}, {}, nullptr);
  for (double side : {1.0, -1.0}) {
    const SurfaceHit h = scene.intersect({0.1, 0.2, 2.0 * side}, {0, 0, -side});
    ASSERT_TRUE(h.hit);
    ASSERT_GE(h.info->light, 0);
    EXPECT_EQ(h.ng.z, 1.0);  // edge_u x edge_v = +z, whichever side the ray came from
  }
}

TEST(EmbreeScene, SharedVerticesShadeSmoothlyAndFacetedMeshesFlat) {
  // An octagonal prism from a lathe shares its vertices between faces: its
  // shading normal near an edge leans toward the radial direction there.
  const RenderScene lathe = build(scene_with(LatheObject{{{1.0, -1.0}, {1.0, 1.0}}, 8, {0, 0, 0}}));
  const double a = kPi / 4 * 0.1;  // 4.5 deg: near the vertex at 0 deg of the face from 0 to 45 deg
  const Vec3 toward{std::cos(a), std::sin(a), 0};
  const SurfaceHit h = lathe.intersect(3.0 * toward, -1.0 * toward);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(length(h.ns), 1.0, 1e-12);
  EXPECT_GT(length(cross(h.ns, h.ng)), 0.1) << "interpolated, not the face normal";

  // Embree's Cornell box OBJ lists every face with its own four vertices:
  // interpolation would only give back the face normal, so none is done.
  MeshObject m;
  m.file = std::string(NEFBM_SOURCE_DIR) + "/configs/meshes/cornell_box_white.obj";
  const RenderScene box = build(scene_with(m));
  const SurfaceHit f = box.intersect({278, 273, -800}, normalize(Vec3{0.01, -0.02, 1}));
  ASSERT_TRUE(f.hit);
  EXPECT_TRUE(f.info->normals.empty());
  EXPECT_EQ(f.ns.x, f.ng.x);
  EXPECT_EQ(f.ns.y, f.ng.y);
  EXPECT_EQ(f.ns.z, f.ng.z);
}

}  // namespace nefbm
