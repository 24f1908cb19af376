#pragma once
// A scene as its YAML file describes it (configs/scenes/README.md): camera,
// image size, lights and objects, every length in scene units (metres), every
// radiance in W/(sr m^2), irradiance in W/m^2, intensity in W/sr. Plain data;
// scene_file.h reads it, embree_scene.h turns it into geometry.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "numeric/vec3.h"
#include "util/error.h"

namespace nefbm {

using Rgb = std::array<double, 3>;
// Rec. 709 / sRGB luminance of linear RGB.
inline double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

struct CameraSpec {
  Vec3 position{0, -6, 2};
  Vec3 look_at{0, 0, 1};
  Vec3 up{0, 0, 1};
  double fov_deg = 35.0;  // full angle across the image's larger dimension
  double aperture = 0.0;  // lens radius; 0 is a pinhole
  double focus = 0.0;     // focus distance; 0 means |look_at - position|
};

struct ImageSpec {
  int width = 640;
  int height = 480;
};

// Lights. A quad light emits only on the side of edge_u x edge_v.
struct EnvironmentLight {
  Rgb radiance{1, 1, 1};
  std::string map;  // lat-long EXR (resolved path), empty for uniform; multiplies radiance
};
struct QuadLight {
  Vec3 corner, edge_u, edge_v;
  Rgb radiance{1, 1, 1};
};
struct SphereLight {
  Vec3 center;
  double radius = 1.0;
  Rgb radiance{1, 1, 1};
};
struct SunLight {
  Vec3 direction{0, 0, 1};  // toward the sun, normalized by the reader
  Rgb irradiance{1, 1, 1};  // on a surface facing the sun
  double angular_diameter_deg = 0.53;
};
struct PointLight {
  Vec3 position;
  Rgb intensity{1, 1, 1};
};
using LightSpec = std::variant<EnvironmentLight, QuadLight, SphereLight, SunLight, PointLight>;

// What an object is made of: a catalog id, a material file, or a plain
// Lambertian albedo.
struct MaterialRef {
  std::string catalog_id;  // one of these three is set
  std::string file;        // resolved against the scene file's folder
  std::optional<Rgb> lambert;
  FileLocation where;      // for messages about it
  std::string field;       // its field in the scene file, e.g. objects[0].material
};

struct TextureRef {
  std::string file;   // EXR or PNG, resolved against the scene file's folder
  double scale = 1.0; // texture repeats per scene unit
};

// Affine transform applied to a mesh: scale, then rotate (degrees about x,
// then y, then z), then translate.
struct Transform {
  Vec3 translate{0, 0, 0};
  Vec3 rotate_deg{0, 0, 0};
  Vec3 scale{1, 1, 1};
};

struct SphereObject {
  Vec3 center;
  double radius = 1.0;
};
struct MeshObject {
  std::string file;  // OBJ, resolved against the scene file's folder
  Transform transform;
};
// Bounds on what a scene file may give, so that every ray Embree traces (in
// single precision) and every image value stays finite: coordinates and
// lengths within +-kMaxSceneCoordinate scene units (float holds 1e38, Embree
// refuses ray origins beyond 1.8e19), emission (radiance W/(sr m^2),
// irradiance W/m^2, intensity W/sr) at most kMaxEmission, far above the sun's
// 2e7 W/(sr m^2) and low enough that a pixel's variance (its square) stays
// within float range.
constexpr double kMaxSceneCoordinate = 1e12;
constexpr double kMaxEmission = 1e15;

// A lathe's size limit: its quads (segments x profile steps), two triangles
// each, about 100 bytes a triangle once built (vertices, indices, BVH).
constexpr int kMaxLatheQuads = 1 << 22;
struct LatheObject {
  std::vector<std::array<double, 2>> profile;  // [r, z] pairs, revolved about +z
  int segments = 96;
  Vec3 center{0, 0, 0};
};
struct BoxObject {
  Vec3 min, max;
};
struct QuadObject {  // two-sided
  Vec3 corner, edge_u, edge_v;
};
using ShapeSpec = std::variant<SphereObject, MeshObject, LatheObject, BoxObject, QuadObject>;

struct ObjectSpec {
  ShapeSpec shape;
  MaterialRef material;
  std::optional<TextureRef> texture;  // modulates the material's diffuse part
};

struct SceneSpec {
  std::string file;  // where it was read from
  std::string name;  // the file's name without .yaml
  // Each input file (mesh, texture, environment map; resolved path) and where
  // the scene first names it, "scene.yaml:12:11 (objects[2].file)": an error
  // in the file is reported with the line that led to it.
  std::map<std::string, std::string> named_at;
  CameraSpec camera;
  ImageSpec image;
  std::vector<LightSpec> lights;
  std::vector<ObjectSpec> objects;
};

}  // namespace nefbm
