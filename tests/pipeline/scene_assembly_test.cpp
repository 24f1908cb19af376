// assemble_scene: objects sharing a material share its file read, its tables
// and its label, whether they name it by catalog id or by file.

#include <string>

#include <gtest/gtest.h>

#include "render/scene_file.h"
#include "scene_assembly.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

const std::string kCatalog = std::string(NEFBM_SOURCE_DIR) + "/configs/materials";

// `count` spheres in a row, each with the material written as `material`.
std::string spheres(int count, const std::string& material, double y) {
  std::string s;
  for (int i = 0; i < count; ++i)
    s += "  - {type: sphere, center: [" + std::to_string(i) + ", " + std::to_string(y) + ", 0], radius: 0.4, material: " +
         material + "}\n";
  return s;
}

}  // namespace

TEST(SceneAssembly, ReadsAndTabulatesEachMaterialOnceWhateverTheObjectCount) {
  test::SpecDir d("scene_assembly");
  const std::string scene = d.write(
      "many.yaml", "camera: {position: [0, -40, 10], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                   "lights: [{type: environment, radiance: [1, 1, 1]}]\nobjects:\n" +
                       spheres(200, "\"0221\"", 0) + spheres(50, "{file: " + kCatalog + "/0221-red-dirt.yaml}", 1) +
                       spheres(60, "\"0901\"", 2) + spheres(30, "{lambert: [0.5, 0.5, 0.5]}", 3));
  AssemblyOptions o;
  o.catalog_dir = kCatalog;
  o.resolution_of = [](const std::string&) {
    const Resolution r{6, 6, 12};
    return ChannelResolutions{r, r, r};
  };
  o.alias_maps = false;
  const AssembledScene a = assemble_scene(load_scene_file(scene), o);
  EXPECT_EQ(a.material_files_read, 2);  // Red Dirt (by id and by file) and Gloss Paint on Metal
  EXPECT_EQ(a.tables_built + a.tables_cached, 6);
  ASSERT_EQ(a.material_names.size(), 340u);
  EXPECT_EQ(a.material_names.front(), "0221 Red Dirt at 6x6x12");
  EXPECT_EQ(a.material_names[249], "0221 Red Dirt at 6x6x12");
  EXPECT_EQ(a.material_names[250].rfind("0901 ", 0), 0u) << a.material_names[250];
  EXPECT_EQ(a.material_names.back(), "lambert [0.5, 0.5, 0.5]");
  EXPECT_EQ(a.material_names, material_labels(a.spec, o));
}

}  // namespace nefbm
