// Up-front memory estimates (pipeline/resource_caps.h): the scene's geometry
// counts, so a scene that would take tens of GB is refused before any work.

#include "resource_caps.h"

#include <string>

#include <gtest/gtest.h>

#include "render/scene_file.h"
#include "support/temp_files.h"
#include "util/error.h"

namespace nefbm {

namespace {
constexpr const char* kHead = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                              "lights: [{type: environment, radiance: [1, 1, 1]}]\nobjects:\n";

// `count` lathes of `segments` x (`points` - 1) quads.
std::string lathes(int count, int segments, int points) {
  std::string profile;
  for (int i = 0; i < points; ++i) profile += (i ? ", [" : "[") + std::to_string(1 + i % 2) + ", " + std::to_string(i) + "]";
  std::string s = kHead;
  for (int i = 0; i < count; ++i)
    s += "  - {type: lathe, segments: " + std::to_string(segments) + ", profile: [" + profile +
         "], material: {lambert: [0.5, 0.5, 0.5]}}\n";
  return s;
}
}  // namespace

// 20 lathes of 2^22 quads took 28 GB and were estimated at 0.014 MiB: now
// their triangles are counted and the render is refused under the default cap.
TEST(ResourceCaps, LargeLathesAreCountedAndRefused) {
  const SceneSpec big = parse_scene(lathes(20, 4096, 1025), "big.yaml");
  const double triangles = 20.0 * 2 * 4096 * 1024;
  EXPECT_EQ(geometry_bytes(big), triangles * kBytesPerPrimitive);
  const ResourceEstimate e = estimate_render(big, {8, 8, 16}, 0, 1, false);
  EXPECT_GT(e.memory_bytes, 28e9);
  EXPECT_EQ(e.largest, "the geometry");
  try {
    check_caps(e, ResourceCaps{}, {"big.yaml", 0, 0}, "scene");
    ADD_FAILURE();
  } catch (const InputError& err) {
    EXPECT_NE(err.message().find("most for the geometry"), std::string::npos) << err.what();
  }
  // One small lathe is far under it.
  EXPECT_EQ(geometry_bytes(parse_scene(lathes(1, 96, 3), "small.yaml")), 2.0 * 96 * 2 * kBytesPerPrimitive);
}

// A mesh's triangles are counted from its faces (an n-gon gives n - 2),
// spheres, boxes and quads by what they are built of.
TEST(ResourceCaps, MeshesSpheresBoxesAndQuadsAreCounted) {
  test::SpecDir d("resource_caps");
  d.write("m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 3 4 5 # a pentagon\nf\t1 3 4\n");
  const std::string scene = d.write("s.yaml", std::string(kHead) +
                                                  "  - {type: mesh, file: m.obj, material: {lambert: [0.5, 0.5, 0.5]}}\n"
                                                  "  - {type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}\n"
                                                  "  - {type: box, min: [0, 0, 0], max: [1, 1, 1], material: {lambert: [0.5, 0.5, 0.5]}}\n");
  EXPECT_EQ(geometry_bytes(load_scene_file(scene)), (1 + 3 + 1 + 1 + 12) * kBytesPerPrimitive);
}

}  // namespace nefbm
