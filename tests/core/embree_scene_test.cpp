#include "render/embree_scene.h"

#include <cmath>
#include <fstream>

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
  EXPECT_TRUE(f.info->corner_normals.empty());
  EXPECT_EQ(f.ns.x, f.ng.x);
  EXPECT_EQ(f.ns.y, f.ng.y);
  EXPECT_EQ(f.ns.z, f.ng.z);
}

// A unit cube whose six faces share its eight vertices, with or without an
// outward vn for each face.
std::string write_cube(const std::string& name, bool with_normals) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream f(path);
  f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  f << "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n";
  const int faces[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {4, 1, 5, 8}};
  for (int i = 0; i < 6; ++i) {
    f << "f";
    for (int c : faces[i]) f << ' ' << c << (with_normals ? "//" + std::to_string(i + 1) : "");
    f << '\n';
  }
  return path;
}

TEST(EmbreeScene, MeshesShadeWithTheirOwnNormalsWhereTheyGiveThem) {
  // Near a corner of the top face (z = 1), seen from above.
  const Vec3 origin{0.9, 0.85, 3.0}, dir{0, 0, -1};
  MeshObject m;
  m.file = write_cube("cube_vn.obj", true);
  const RenderScene authored = build(scene_with(m));
  const SurfaceHit a = authored.intersect(origin, dir);
  ASSERT_TRUE(a.hit);
  EXPECT_NEAR(a.ns.z, 1.0, 1e-7) << "the file's vn 0 0 1 for every corner of the top face";
  EXPECT_NEAR(a.ng.z, 1.0, 1e-15);

  m.file = write_cube("cube.obj", false);
  const RenderScene computed = build(scene_with(m));
  const SurfaceHit c = computed.intersect(origin, dir);
  ASSERT_TRUE(c.hit);
  EXPECT_GT(c.ns.x, 0.2) << "without vn: smoothed over the faces sharing the corner (1, 1, 1)";
  EXPECT_GT(c.ns.y, 0.2);
  EXPECT_NEAR(length(c.ns), 1.0, 1e-12);

  // Normals move with the mesh by the inverse transpose: a square at z = 0
  // with vn (1, 0, 1), scaled by 2 in x, then turned 90 deg about z, shades
  // with (0, 1, 2) / sqrt(5), not with the (0, 2, 1) / sqrt(5) of moving the
  // normal like a point.
  const std::string path = ::testing::TempDir() + "tilted.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 1 0 1\nf 1//1 2//1 3//1 4//1\n";
  m.file = path;
  m.transform.scale = {2, 1, 1};
  m.transform.rotate_deg = {0, 0, 90};
  const RenderScene moved = build(scene_with(m));
  const SurfaceHit t = moved.intersect({-0.5, 1.0, 2.0}, {0, 0, -1});
  ASSERT_TRUE(t.hit);
  EXPECT_NEAR(t.ns.x, 0.0, 1e-7);
  EXPECT_NEAR(t.ns.y, 1.0 / std::sqrt(5.0), 1e-7);
  EXPECT_NEAR(t.ns.z, 2.0 / std::sqrt(5.0), 1e-7);
}

}  // namespace nefbm
