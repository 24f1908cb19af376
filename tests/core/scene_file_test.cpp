#include "render/scene_file.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "util/error.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;

// Line numbers below refer to these texts, joined in this order (kValid).
const std::string kCamera = R"(camera:
  position: [0, -6, 2]
  look_at: [0, 0, 1]
  up: [0, 0, 1]
  fov_deg: 35
  aperture: 0.01
  focus: 5
)";
const std::string kImage = "image: {width: 640, height: 480}\n";
const std::string kLights = R"(lights:
  - {type: environment, radiance: [0.1, 0.2, 0.3], map: sky.exr}
  - {type: quad, corner: [-1, -1, 4], edge_u: [2, 0, 0], edge_v: [0, 2, 0], radiance: [5, 6, 7]}
  - {type: sphere, center: [2, 2, 3], radius: 0.5, radiance: [10, 9, 8]}
  - {type: sun, direction: [0, 3, 4], irradiance: [1000, 900, 800], angular_diameter_deg: 0.6}
  - {type: point, position: [1, 2, 3], intensity: [100, 110, 120]}
)";
const std::string kObjects = R"(objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: "0221"}
  - type: mesh
    file: meshes/x.obj
    transform: {translate: [1, 2, 3], rotate_deg: [0, 0, 90], scale: [2, 2, 2]}
    material: {file: mat.yaml}
  - type: lathe
    profile: [[0, 0], [0.5, 0.2], [0.3, 1]]
    segments: 64
    center: [1, 0, 0]
    material: "0901"
  - {type: box, min: [-1, -1, 0], max: [1, 1, 2], material: "0501", texture: {file: tex.png, scale: 4}}
  - type: quad
    corner: [-5, -5, 0]
    edge_u: [10, 0, 0]
    edge_v: [0, 10, 0]
    material: {lambert: [0.5, 0.25, 1]}
)";
const std::string kValid = kCamera + kImage + kLights + kObjects;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

void write(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

// The files kValid refers to, under /tmp/nefbm_scene_<pid>/<sub>/, removed afterwards.
class SceneFiles : public ::testing::Test {
 protected:
  fs::path root = "/tmp/nefbm_scene_" + std::to_string(::getpid());
  fs::path dir = root / "scenes";
  std::string scene = (dir / "test.yaml").string();

  void SetUp() override {
    for (const char* f : {"sky.exr", "meshes/x.obj", "mat.yaml", "tex.png"}) write(dir / f, "x");
  }
  void TearDown() override { fs::remove_all(root); }
};

struct Refusal {
  const char* what;
  std::string text;
  std::string field;  // expected InputError::field()
  int line;           // expected line
  std::string says;   // expected in the message, or empty
};

void expect_refused(const Refusal& c, const std::string& scene) {
  try {
    parse_scene(c.text, scene);
    ADD_FAILURE() << c.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), c.field) << c.what << ": " << e.what();
    EXPECT_EQ(e.location().line, c.line) << c.what << ": " << e.what();
    EXPECT_EQ(e.location().file, scene) << c.what;
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.what << ": " << e.what();
  }
}

}  // namespace

TEST_F(SceneFiles, EveryLightAndObjectTypeParses) {
  const SceneSpec s = parse_scene(kValid, scene);
  EXPECT_EQ(s.file, scene);
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.camera.position.y, -6.0);
  EXPECT_EQ(s.camera.look_at.z, 1.0);
  EXPECT_EQ(s.camera.fov_deg, 35.0);
  EXPECT_EQ(s.camera.aperture, 0.01);
  EXPECT_EQ(s.camera.focus, 5.0);
  EXPECT_EQ(s.image.width, 640);
  EXPECT_EQ(s.image.height, 480);

  ASSERT_EQ(s.lights.size(), 5u);
  const auto& env = std::get<EnvironmentLight>(s.lights[0]);
  EXPECT_EQ(env.radiance, (Rgb{0.1, 0.2, 0.3}));
  EXPECT_EQ(env.map, (dir / "sky.exr").string());
  const auto& quad = std::get<QuadLight>(s.lights[1]);
  EXPECT_EQ(quad.corner.z, 4.0);
  EXPECT_EQ(quad.edge_u.x, 2.0);
  EXPECT_EQ(quad.edge_v.y, 2.0);
  EXPECT_EQ(quad.radiance, (Rgb{5, 6, 7}));
  const auto& ball = std::get<SphereLight>(s.lights[2]);
  EXPECT_EQ(ball.center.x, 2.0);
  EXPECT_EQ(ball.radius, 0.5);
  EXPECT_EQ(ball.radiance, (Rgb{10, 9, 8}));
  const auto& sun = std::get<SunLight>(s.lights[3]);
  EXPECT_DOUBLE_EQ(sun.direction.y, 0.6);  // [0, 3, 4] normalized
  EXPECT_DOUBLE_EQ(sun.direction.z, 0.8);
  EXPECT_EQ(sun.irradiance, (Rgb{1000, 900, 800}));
  EXPECT_EQ(sun.angular_diameter_deg, 0.6);
  const auto& point = std::get<PointLight>(s.lights[4]);
  EXPECT_EQ(point.position.z, 3.0);
  EXPECT_EQ(point.intensity, (Rgb{100, 110, 120}));

  ASSERT_EQ(s.objects.size(), 5u);
  const auto& sphere = std::get<SphereObject>(s.objects[0].shape);
  EXPECT_EQ(sphere.center.z, 1.0);
  EXPECT_EQ(sphere.radius, 1.0);
  EXPECT_EQ(s.objects[0].material.catalog_id, "0221");
  EXPECT_EQ(s.objects[0].material.where.line, 16);
  EXPECT_EQ(s.objects[0].material.where.file, scene);
  EXPECT_FALSE(s.objects[0].texture);
  const auto& mesh = std::get<MeshObject>(s.objects[1].shape);
  EXPECT_EQ(mesh.file, (dir / "meshes/x.obj").string());
  EXPECT_EQ(mesh.transform.translate.y, 2.0);
  EXPECT_EQ(mesh.transform.rotate_deg.z, 90.0);
  EXPECT_EQ(mesh.transform.scale.x, 2.0);
  EXPECT_EQ(s.objects[1].material.file, (dir / "mat.yaml").string());
  EXPECT_TRUE(s.objects[1].material.catalog_id.empty());
  EXPECT_EQ(s.objects[1].material.where.line, 20);
  const auto& lathe = std::get<LatheObject>(s.objects[2].shape);
  ASSERT_EQ(lathe.profile.size(), 3u);
  EXPECT_EQ(lathe.profile[1][0], 0.5);
  EXPECT_EQ(lathe.profile[1][1], 0.2);
  EXPECT_EQ(lathe.segments, 64);
  EXPECT_EQ(lathe.center.x, 1.0);
  EXPECT_EQ(s.objects[2].material.catalog_id, "0901");
  const auto& box = std::get<BoxObject>(s.objects[3].shape);
  EXPECT_EQ(box.min.x, -1.0);
  EXPECT_EQ(box.max.z, 2.0);
  ASSERT_TRUE(s.objects[3].texture);
  EXPECT_EQ(s.objects[3].texture->file, (dir / "tex.png").string());
  EXPECT_EQ(s.objects[3].texture->scale, 4.0);
  const auto& plane = std::get<QuadObject>(s.objects[4].shape);
  EXPECT_EQ(plane.corner.x, -5.0);
  EXPECT_EQ(plane.edge_u.x, 10.0);
  EXPECT_EQ(plane.edge_v.y, 10.0);
  ASSERT_TRUE(s.objects[4].material.lambert);
  EXPECT_EQ(*s.objects[4].material.lambert, (Rgb{0.5, 0.25, 1}));
  EXPECT_EQ(s.objects[4].material.where.line, 31);
}

TEST_F(SceneFiles, OptionalKeysTakeTheirDefaults) {
  const std::string text = R"(camera: {position: [0, -4, 0], look_at: [0, 0, 0]}
image: {width: 64, height: 64}
lights: [{type: environment}, {type: sun, direction: [0, 0, 2], irradiance: [1, 1, 1]}]
objects:
  - {type: lathe, profile: [[0, 0], [1, 1]], material: "0221"}
  - {type: mesh, file: meshes/x.obj, material: "0221", texture: {file: tex.png}}
)";
  const SceneSpec s = parse_scene(text, scene);
  const CameraSpec camera;
  EXPECT_EQ(s.camera.up.z, camera.up.z);
  EXPECT_EQ(s.camera.fov_deg, camera.fov_deg);
  EXPECT_EQ(s.camera.aperture, 0.0);
  EXPECT_EQ(s.camera.focus, 0.0);
  const auto& env = std::get<EnvironmentLight>(s.lights[0]);
  EXPECT_EQ(env.radiance, (Rgb{1, 1, 1}));
  EXPECT_TRUE(env.map.empty());
  const auto& sun = std::get<SunLight>(s.lights[1]);
  EXPECT_EQ(sun.direction.z, 1.0);
  EXPECT_EQ(sun.angular_diameter_deg, SunLight{}.angular_diameter_deg);
  const auto& lathe = std::get<LatheObject>(s.objects[0].shape);
  EXPECT_EQ(lathe.segments, LatheObject{}.segments);
  EXPECT_EQ(lathe.center.z, 0.0);
  const auto& mesh = std::get<MeshObject>(s.objects[1].shape);
  EXPECT_EQ(mesh.transform.scale.y, 1.0);
  EXPECT_EQ(mesh.transform.translate.x, 0.0);
  EXPECT_EQ(s.objects[1].texture->scale, 1.0);
}

TEST_F(SceneFiles, LightsAreOptional) {
  const SceneSpec s = parse_scene(kCamera + kImage + kObjects, scene);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.objects.size(), 5u);
}

TEST_F(SceneFiles, EveryRuleIsRefusedWithFieldAndLine) {
  const std::string no_lights = kCamera + kImage + kObjects;
  const std::vector<Refusal> cases{
      {"not a map", "- 1\n- 2\n", "", 1, "must be a mapping"},
      {"yaml syntax", replace(kValid, "max: [1, 1, 2]", "max: [1, 1, 2"), "", 26, "YAML syntax error"},
      {"duplicate key", replace(kValid, "  fov_deg: 35\n", "  fov_deg: 35\n  fov_deg: 36\n"),
       "camera.fov_deg", 6, "duplicate key"},
      {"missing camera", kImage + kLights + kObjects, "camera", 1, "missing required field"},
      {"missing image", kCamera + kLights + kObjects, "image", 1, "missing required field"},
      {"missing objects", kCamera + kImage + kLights, "objects", 1, "missing required field"},
      {"unknown root key", replace(kValid, "lights:", "light:"), "light", 9, "did you mean 'lights'?"},
      {"unknown root key, no hint", kValid + "notes: x\n", "notes", 32, "unknown key for a scene"},
      // camera
      {"camera not a map", replace(kValid, kCamera, "camera: [1, 2]\n"), "camera", 1, "mapping"},
      {"unknown camera key", replace(kValid, "fov_deg: 35", "fov: 35"), "camera.fov", 5,
       "did you mean 'fov_deg'?"},
      {"missing position", replace(kValid, "  position: [0, -6, 2]\n", ""), "camera.position", 2, "missing"},
      {"missing look_at", replace(kValid, "  look_at: [0, 0, 1]\n", ""), "camera.look_at", 2, "missing"},
      {"two numbers", replace(kValid, "position: [0, -6, 2]", "position: [0, -6]"), "camera.position", 2,
       "3 numbers"},
      {"four numbers", replace(kValid, "position: [0, -6, 2]", "position: [0, -6, 2, 1]"), "camera.position",
       2, "3 numbers"},
      {"vector not a sequence", replace(kValid, "position: [0, -6, 2]", "position: 3"), "camera.position", 2,
       "3 numbers"},
      {"not a number", replace(kValid, "position: [0, -6, 2]", "position: [0, -6, x]"), "camera.position[2]",
       2, "expected a number"},
      {"quoted number", replace(kValid, "position: [0, -6, 2]", "position: [0, \"-6\", 2]"),
       "camera.position[1]", 2, "quoted"},
      {"not finite", replace(kValid, "position: [0, -6, 2]", "position: [inf, -6, 2]"), "camera.position[0]",
       2, "finite"},
      {"position beyond the scene's bounds", replace(kValid, "position: [0, -6, 2]", "position: [0, -1e25, 2]"),
       "camera.position[1]", 2, "within +-1e+12 scene units"},
      {"look_at beyond the scene's bounds", replace(kValid, "look_at: [0, 0, 1]", "look_at: [0, 1e300, 1]"),
       "camera.look_at[1]", 3, "within +-1e+12"},
      {"aperture beyond the scene's bounds", replace(kValid, "aperture: 0.01", "aperture: 1e20"), "camera.aperture", 6,
       "within +-1e+12"},
      {"radius beyond the scene's bounds", replace(kValid, "radius: 1, material", "radius: 2e12, material"),
       "objects[0].radius", 16, "within +-1e+12"},
      {"lathe profile beyond the scene's bounds", replace(kValid, "[0.3, 1]]", "[0.3, 1e13]]"),
       "objects[2].profile[2][1]", 22, "within +-1e+12"},
      {"radiance beyond the bound", replace(kValid, "radiance: [5, 6, 7]", "radiance: [5, 6e15, 7]"),
       "lights[1].radiance[1]", 11, "[0, 1e+15]"},
      {"intensity beyond the bound", replace(kValid, "intensity: [100, 110, 120]", "intensity: [1e300, 110, 120]"),
       "lights[4].intensity[0]", 14, "[0, 1e+15]"},
      {"look_at at position", replace(kValid, "look_at: [0, 0, 1]", "look_at: [0, -6, 2]"), "camera.look_at",
       3, "must differ from position"},
      {"up parallel", replace(kValid, "up: [0, 0, 1]", "up: [0, 12, -2]"), "camera.up", 4, "parallel"},
      {"up zero", replace(kValid, "up: [0, 0, 1]", "up: [0, 0, 0]"), "camera.up", 4, "zero"},
      {"default up parallel",
       replace(replace(kValid, "look_at: [0, 0, 1]", "look_at: [0, -6, 0]"), "  up: [0, 0, 1]\n", ""),
       "camera", 2, "default up"},
      {"fov zero", replace(kValid, "fov_deg: 35", "fov_deg: 0"), "camera.fov_deg", 5, "(0, 180)"},
      {"fov 180", replace(kValid, "fov_deg: 35", "fov_deg: 180"), "camera.fov_deg", 5, "(0, 180)"},
      {"aperture negative", replace(kValid, "aperture: 0.01", "aperture: -0.01"), "camera.aperture", 6,
       ">= 0"},
      {"focus negative", replace(kValid, "focus: 5", "focus: -5"), "camera.focus", 7, ">= 0"},
      // image
      {"image not a map", replace(kValid, kImage, "image: 640\n"), "image", 8, "mapping"},
      {"unknown image key", replace(kValid, "height: 480", "height: 480, depth: 3"), "image.depth", 8,
       "unknown key"},
      {"missing height", replace(kValid, ", height: 480", ""), "image.height", 8, "missing"},
      {"width zero", replace(kValid, "width: 640", "width: 0"), "image.width", 8, "[1, 65536]"},
      {"width too large", replace(kValid, "width: 640", "width: 65537"), "image.width", 8, "[1, 65536]"},
      {"width huge", replace(kValid, "width: 640", "width: 99999999999999999999"), "image.width", 8,
       "[1, 65536]"},
      {"width fractional", replace(kValid, "width: 640", "width: 640.5"), "image.width", 8, "integer"},
      {"width written as real", replace(kValid, "width: 640", "width: 640.0"), "image.width", 8, "integer"},
      {"width exponent", replace(kValid, "width: 640", "width: 6.4e2"), "image.width", 8, "integer"},
      {"width quoted", replace(kValid, "width: 640", "width: \"640\""), "image.width", 8, "quoted"},
      {"height negative", replace(kValid, "height: 480", "height: -480"), "image.height", 8, "[1, 65536]"},
      // lights
      {"lights not a sequence", kCamera + kImage + "lights: {type: sun}\n" + kObjects, "lights", 9,
       "sequence"},
      {"light not a map",
       replace(kValid, "{type: environment, radiance: [0.1, 0.2, 0.3], map: sky.exr}", "5"), "lights[0]", 10,
       "mapping"},
      {"light without type", replace(kValid, "{type: point, ", "{"), "lights[4].type", 14, "missing"},
      {"unknown light type", replace(kValid, "type: point", "type: spot"), "lights[4].type", 14,
       "one of: environment, quad, sphere, sun, point"},
      {"misspelt light type", replace(kValid, "type: point", "type: pont"), "lights[4].type", 14,
       "did you mean 'point'?"},
      {"unknown light key", replace(kValid, "intensity: [100", "intensty: [100"), "lights[4].intensty", 14,
       "did you mean 'intensity'?"},
      {"key of another type", replace(kValid, "radius: 0.5, radiance", "radius: 0.5, intensity"),
       "lights[2].intensity", 12, "unknown key for a sphere light"},
      {"env map missing", replace(kValid, "map: sky.exr", "map: nosky.exr"), "lights[0].map", 10,
       "no such file: " + (dir / "nosky.exr").string()},
      {"env map a folder", replace(kValid, "map: sky.exr", "map: meshes"), "lights[0].map", 10,
       "not a regular file"},
      {"env map empty", replace(kValid, "map: sky.exr", "map: \"\""), "lights[0].map", 10, "empty"},
      {"negative radiance", replace(kValid, "radiance: [5, 6, 7]", "radiance: [5, 6, -7]"),
       "lights[1].radiance[2]", 11, ">= 0"},
      {"radiance two numbers", replace(kValid, "radiance: [5, 6, 7]", "radiance: [5, 6]"),
       "lights[1].radiance", 11, "3 numbers"},
      {"quad light parallel edges", replace(kValid, "edge_v: [0, 2, 0]", "edge_v: [-4, 0, 0]"),
       "lights[1].edge_v", 11, "parallel"},
      {"quad light zero edge", replace(kValid, "edge_u: [2, 0, 0]", "edge_u: [0, 0, 0]"), "lights[1].edge_v",
       11, "parallel"},
      {"quad light without radiance", replace(kValid, ", radiance: [5, 6, 7]", ""), "lights[1].radiance", 11,
       "missing"},
      {"sphere light radius zero", replace(kValid, "radius: 0.5", "radius: 0"), "lights[2].radius", 12,
       "> 0"},
      {"sun direction zero", replace(kValid, "direction: [0, 3, 4]", "direction: [0, 0, 0]"),
       "lights[3].direction", 13, "zero"},
      {"sun diameter zero", replace(kValid, "angular_diameter_deg: 0.6", "angular_diameter_deg: 0"),
       "lights[3].angular_diameter_deg", 13, "(0, 90)"},
      {"sun diameter 90", replace(kValid, "angular_diameter_deg: 0.6", "angular_diameter_deg: 90"),
       "lights[3].angular_diameter_deg", 13, "(0, 90)"},
      {"sun diameter unit", replace(kValid, "angular_diameter_deg: 0.6", "angular_diameter: 0.6"),
       "lights[3].angular_diameter", 13, "did you mean 'angular_diameter_deg'?"},
      {"point light without intensity", replace(kValid, ", intensity: [100, 110, 120]", ""),
       "lights[4].intensity", 14, "missing"},
      // objects
      {"objects empty", no_lights.substr(0, no_lights.find("objects:")) + "objects: []\n", "objects", 9,
       "at least one"},
      {"objects not a sequence", no_lights.substr(0, no_lights.find("objects:")) + "objects: 3\n", "objects",
       9, "sequence"},
      {"unknown object type", replace(kValid, "type: box", "type: cube"), "objects[3].type", 26,
       "one of: sphere, mesh, lathe, box, quad"},
      {"misspelt object type", replace(kValid, "type: sphere, center: [0", "type: sphre, center: [0"),
       "objects[0].type", 16, "did you mean 'sphere'?"},
      {"unknown object key", replace(kValid, "center: [0, 0, 1]", "centre: [0, 0, 1]"), "objects[0].centre",
       16, "did you mean 'center'?"},
      {"sphere radius negative", replace(kValid, "radius: 1, material", "radius: -1, material"),
       "objects[0].radius", 16, "> 0"},
      {"sphere without center", replace(kValid, "center: [0, 0, 1], ", ""), "objects[0].center", 16,
       "missing"},
      {"object without material", replace(kValid, ", material: \"0221\"", ""), "objects[0].material", 16,
       "missing"},
      {"plain catalog id", replace(kValid, "material: \"0221\"", "material: 0221"), "objects[0].material", 16,
       "write material: \"0221\""},
      {"empty catalog id", replace(kValid, "material: \"0221\"", "material: \"\""), "objects[0].material", 16,
       "empty"},
      {"material a sequence", replace(kValid, "material: \"0221\"", "material: [1, 2]"),
       "objects[0].material", 16, "quoted catalog id"},
      {"material file and lambert",
       replace(kValid, "{file: mat.yaml}", "{file: mat.yaml, lambert: [1, 1, 1]}"), "objects[1].material", 20,
       "exactly one"},
      {"material neither", replace(kValid, "{file: mat.yaml}", "{}"), "objects[1].material", 20,
       "exactly one"},
      {"material unknown key", replace(kValid, "{file: mat.yaml}", "{files: mat.yaml}"),
       "objects[1].material.files", 20, "did you mean 'file'?"},
      {"material file missing", replace(kValid, "{file: mat.yaml}", "{file: none.yaml}"),
       "objects[1].material.file", 20, "scenes/none.yaml"},
      {"lambert above 1", replace(kValid, "lambert: [0.5, 0.25, 1]", "lambert: [1.5, 0.25, 1]"),
       "objects[4].material.lambert[0]", 31, "[0, 1]"},
      {"lambert negative", replace(kValid, "lambert: [0.5, 0.25, 1]", "lambert: [0.5, -0.25, 1]"),
       "objects[4].material.lambert[1]", 31, ">= 0"},
      {"mesh without file", replace(kValid, "    file: meshes/x.obj\n", ""), "objects[1].file", 17,
       "missing"},
      {"mesh file missing", replace(kValid, "file: meshes/x.obj", "file: meshes/y.obj"), "objects[1].file",
       18, "scenes/meshes/y.obj"},
      {"transform a sequence",
       replace(kValid, "{translate: [1, 2, 3], rotate_deg: [0, 0, 90], scale: [2, 2, 2]}", "[1, 2]"),
       "objects[1].transform", 19, "mapping"},
      {"transform scale zero", replace(kValid, "scale: [2, 2, 2]", "scale: [2, 0, 2]"),
       "objects[1].transform.scale[1]", 19, "zero"},
      {"transform unknown key", replace(kValid, "rotate_deg: [0, 0, 90]", "rotate: [0, 0, 90]"),
       "objects[1].transform.rotate", 19, "did you mean 'rotate_deg'?"},
      {"profile one pair", replace(kValid, "[[0, 0], [0.5, 0.2], [0.3, 1]]", "[[0, 0]]"),
       "objects[2].profile", 22, "at least 2"},
      {"profile not a sequence", replace(kValid, "[[0, 0], [0.5, 0.2], [0.3, 1]]", "7"), "objects[2].profile",
       22, "sequence"},
      {"profile negative r", replace(kValid, "[0.5, 0.2]", "[-0.5, 0.2]"), "objects[2].profile[1][0]", 22,
       ">= 0"},
      {"profile not a pair", replace(kValid, "[0.5, 0.2]", "[0.5, 0.2, 1]"), "objects[2].profile[1]", 22,
       "pair"},
      {"segments two", replace(kValid, "segments: 64", "segments: 2"), "objects[2].segments", 23, "in [3, 4194304]"},
      {"lathe too large", replace(kValid, "segments: 64", "segments: 2100000"), "objects[2].segments", 23,
       "4200000 quads, more than the 4194304"},
      {"segments fractional", replace(kValid, "segments: 64", "segments: 64.5"), "objects[2].segments", 23,
       "integer"},
      {"lathe center", replace(kValid, "center: [1, 0, 0]", "center: [1, 0]"), "objects[2].center", 24,
       "3 numbers"},
      {"box min above max", replace(kValid, "max: [1, 1, 2]", "max: [1, -2, 2]"), "objects[3].max", 26,
       "must exceed min"},
      {"box flat", replace(kValid, "max: [1, 1, 2]", "max: [1, 1, 0]"), "objects[3].max", 26,
       "must exceed min"},
      {"texture file missing", replace(kValid, "file: tex.png", "file: none.png"), "objects[3].texture.file",
       26, "scenes/none.png"},
      {"texture scale zero", replace(kValid, "scale: 4", "scale: 0"), "objects[3].texture.scale", 26, "> 0"},
      {"texture unknown key", replace(kValid, "scale: 4", "repeat: 4"), "objects[3].texture.repeat", 26,
       "unknown key for a texture"},
      {"texture not a map", replace(kValid, "texture: {file: tex.png, scale: 4}", "texture: tex.png"),
       "objects[3].texture", 26, "mapping"},
      {"quad parallel edges", replace(kValid, "edge_v: [0, 10, 0]", "edge_v: [20, 0, 0]"),
       "objects[4].edge_v", 30, "parallel"},
      {"quad without corner", replace(kValid, "    corner: [-5, -5, 0]\n", ""), "objects[4].corner", 27,
       "missing"},
  };
  for (const Refusal& c : cases) expect_refused(c, scene);
}

TEST_F(SceneFiles, PathsResolveAgainstTheScenesFolder) {
  write(root / "shared/mat.yaml", "x");
  write(root / "abs.obj", "x");
  const std::string text = replace(replace(kValid, "{file: mat.yaml}", "{file: ../shared/mat.yaml}"),
                                   "file: meshes/x.obj", "file: " + (root / "abs.obj").string());
  const SceneSpec s = parse_scene(text, scene);
  EXPECT_EQ(s.objects[1].material.file, (dir / "../shared/mat.yaml").string());
  EXPECT_EQ(std::get<MeshObject>(s.objects[1].shape).file, (root / "abs.obj").string());

  // A scene named relative to the working directory gives paths relative to it.
  const fs::path rel = fs::relative(dir, fs::current_path());
  ASSERT_FALSE(rel.empty());
  const SceneSpec r = parse_scene(kValid, (rel / "test.yaml").string());
  EXPECT_EQ(std::get<MeshObject>(r.objects[1].shape).file, (rel / "meshes/x.obj").string());
  EXPECT_EQ(r.objects[3].texture->file, (rel / "tex.png").string());

  // A scene named without a folder resolves against the working directory, which has no sky.exr.
  expect_refused({"resolved in cwd", kValid, "lights[0].map", 10, "no such file: sky.exr"}, "test.yaml");
}

TEST_F(SceneFiles, LoadsFromAFileAndNamesAMissingOne) {
  write(scene, kValid);
  const SceneSpec s = load_scene_file(scene);
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.objects.size(), 5u);
  try {
    load_scene_file((dir / "none.yaml").string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, (dir / "none.yaml").string());
  }
}

// Every shipped scene loads, and every catalog id it names is in the catalog.
TEST(ShippedScenes, AllLoad) {
  const fs::path source = NEFBM_SOURCE_DIR;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(source / "configs/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      const SceneSpec s = load_scene_file(entry.path().string());
      names.push_back(s.name);
      for (const ObjectSpec& o : s.objects) {
        if (o.material.catalog_id.empty()) continue;
        bool found = false;
        for (const auto& m : fs::directory_iterator(source / "configs/materials"))
          found = found || m.path().filename().string().starts_with(o.material.catalog_id + "-");
        EXPECT_TRUE(found) << o.material.where.str() << ": no catalog material " << o.material.catalog_id;
      }
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"cornell", "cubes", "furnace", "glossy-sphere", "grazing", "metallic-vases", "standard-object",
                                      "vases"}));
}

}  // namespace nefbm
