#include "render/scene_file.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "io/material_file.h"
#include "io/path_rules.h"
#include "io/yaml_field.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kRootKeys{"camera", "image", "lights", "objects"};
const std::vector<std::string> kCameraKeys{"position", "look_at", "up", "fov_deg", "aperture", "focus"};
const std::vector<std::string> kImageKeys{"width", "height"};
const std::vector<std::string> kLightTypes{"environment", "quad", "sphere", "sun", "point"};
const std::vector<std::string> kObjectTypes{"sphere", "mesh", "lathe", "box", "quad"};
const std::vector<std::string> kMaterialKeys{"file", "lambert"};
const std::vector<std::string> kTextureKeys{"file", "scale"};
const std::vector<std::string> kTransformKeys{"translate", "rotate_deg", "scale"};

std::string fmt(double v) { return shortest_text(v); }

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& known) {
  const auto like = resembles(word, known);
  return like ? "; did you mean '" + *like + "'?" : "";
}

// Every key of `map` must be in `known`; an unknown one is refused where it stands.
void only_keys(const YamlField& map, const std::vector<std::string>& known, const std::string& what) {
  for (const std::string& key : map.keys())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError(map.key_location(key), map.path().empty() ? excerpt(key) : map.path() + "." + excerpt(key),
                       "unknown key for " + what + " (known: " + join(known) + ")" + suggestion(key, known));
}

std::string one_of(const YamlField& f, const std::vector<std::string>& options, const std::string& what) {
  const std::string s = f.text();
  if (std::find(options.begin(), options.end(), s) == options.end())
    f.fail("unknown " + what + " '" + excerpt(s) + "' (one of: " + join(options) + ")" + suggestion(s, options));
  return s;
}

double positive(const YamlField& f) {
  const double v = f.number();
  if (!(v > 0.0)) f.fail("must be > 0, got " + fmt(v));
  return v;
}

double non_negative(const YamlField& f) {
  const double v = f.number();
  if (v < 0.0) f.fail("must be >= 0, got " + fmt(v));
  return v;
}

// A number in the open interval (lo, hi).
double between(const YamlField& f, double lo, double hi) {
  const double v = f.number();
  if (!(v > lo && v < hi)) f.fail("must lie in (" + fmt(lo) + ", " + fmt(hi) + "), got " + fmt(v));
  return v;
}

// A coordinate or length within the scene's bounds (kMaxSceneCoordinate).
double coordinate(const YamlField& f) {
  const double v = f.number();
  if (std::fabs(v) > kMaxSceneCoordinate)
    f.fail("must lie within +-" + fmt(kMaxSceneCoordinate) + " scene units (rays are traced in single precision), got " + fmt(v));
  return v;
}

Vec3 vec3(const YamlField& f) {
  if (!f.is_sequence() || f.size() != 3) f.fail("expected [x, y, z], a sequence of 3 numbers");
  return {coordinate(f[0]), coordinate(f[1]), coordinate(f[2])};
}

// Lengths within the scene's bounds: > 0, or >= 0.
double positive_length(const YamlField& f) {
  coordinate(f);
  return positive(f);
}
double non_negative_length(const YamlField& f) {
  coordinate(f);
  return non_negative(f);
}

// Three numbers in [0, max]: an albedo (max 1) or an emission (kMaxEmission).
Rgb colour(const YamlField& f, double max) {
  if (!f.is_sequence() || f.size() != 3) f.fail("expected [r, g, b], a sequence of 3 numbers");
  Rgb c;
  for (size_t i = 0; i < 3; ++i) {
    c[i] = non_negative(f[i]);
    if (c[i] > max) f[i].fail("must lie in [0, " + fmt(max) + "], got " + fmt(c[i]));
  }
  return c;
}

// Parallel or either one zero, to a relative 1e-9 (the sine of the angle between them).
bool parallel(const Vec3& a, const Vec3& b) { return !(length(cross(a, b)) > 1e-9 * length(a) * length(b)); }

// The edges of a quad light or object: corner, edge_u, edge_v.
void read_quad(const YamlField& f, Vec3& corner, Vec3& edge_u, Vec3& edge_v) {
  corner = vec3(f.require("corner"));
  edge_u = vec3(f.require("edge_u"));
  const YamlField v = f.require("edge_v");
  edge_v = vec3(v);
  if (parallel(edge_u, edge_v))
    v.fail("edge_u and edge_v are parallel (or one is zero): the quad has no area");
}

class Reader {
 public:
  explicit Reader(const std::string& path) : folder_(fs::path(path).parent_path()) {}

  SceneSpec read(const YamlField& root) const {
    root.expect_root(kRootKeys, "a scene file");
    only_keys(root, kRootKeys, "a scene");
    SceneSpec s;
    s.file = root.file();
    s.name = fs::path(s.file).filename().string();
    if (s.name.size() > 5 && s.name.ends_with(".yaml")) s.name.resize(s.name.size() - 5);
    s.camera = read_camera(root.require("camera"));
    s.image = read_image(root.require("image"));
    if (const auto lights = root.find("lights")) {
      lights->expect_sequence(false);
      for (size_t i = 0; i < lights->size(); ++i) s.lights.push_back(read_light((*lights)[i]));
    }
    const YamlField objects = root.require("objects");
    objects.expect_sequence(true);
    for (size_t i = 0; i < objects.size(); ++i) s.objects.push_back(read_object(objects[i]));
    s.named_at = std::move(named_at_);
    return s;
  }

 private:
  fs::path folder_;
  mutable std::map<std::string, std::string> named_at_;  // SceneSpec::named_at, as the files are read

  // A path relative to the scene's folder (or absolute) naming an existing
  // file; a relative one stays within the scene's repository (io/path_rules.h).
  std::string existing_file(const YamlField& f) const {
    const std::string written = f.text();
    if (written.empty()) f.fail("must not be empty");
    const std::string resolved = spec_input_path(folder_, written, f.location(), f.path()).string();
    std::error_code ec;
    if (!fs::exists(resolved, ec)) f.fail("no such file: " + resolved);
    if (!fs::is_regular_file(resolved, ec)) f.fail("not a regular file: " + resolved);
    named_at_.emplace(resolved, f.location().str() + " (" + f.path() + ")");
    return resolved;
  }

  static CameraSpec read_camera(const YamlField& f) {
    f.expect_map();
    only_keys(f, kCameraKeys, "the camera");
    CameraSpec c;
    c.position = vec3(f.require("position"));
    const YamlField look = f.require("look_at");
    c.look_at = vec3(look);
    const Vec3 view = c.look_at - c.position;
    if (!(length(view) > 0.0)) look.fail("must differ from position");
    const auto up = f.find("up");
    if (up) c.up = vec3(*up);
    if (parallel(view, c.up)) {
      if (up) up->fail("is zero or parallel to the view direction look_at - position");
      f.fail("the default up [0, 0, 1] is parallel to the view direction look_at - position; give up:");
    }
    if (const auto fov = f.find("fov_deg")) c.fov_deg = between(*fov, 0.0, 180.0);
    if (const auto a = f.find("aperture")) c.aperture = non_negative_length(*a);
    if (const auto d = f.find("focus")) c.focus = non_negative_length(*d);
    return c;
  }

  static ImageSpec read_image(const YamlField& f) {
    f.expect_map();
    only_keys(f, kImageKeys, "the image");
    return {f.require("width").integer(1, 65536), f.require("height").integer(1, 65536)};
  }

  LightSpec read_light(const YamlField& f) const {
    f.expect_map();
    const std::string type = one_of(f.require("type"), kLightTypes, "light type");
    if (type == "environment") {
      only_keys(f, {"type", "radiance", "map"}, "an environment light");
      EnvironmentLight l;
      if (const auto r = f.find("radiance")) l.radiance = colour(*r, kMaxEmission);
      if (const auto m = f.find("map")) l.map = existing_file(*m);
      return l;
    }
    if (type == "quad") {
      only_keys(f, {"type", "corner", "edge_u", "edge_v", "radiance"}, "a quad light");
      QuadLight l;
      read_quad(f, l.corner, l.edge_u, l.edge_v);
      l.radiance = colour(f.require("radiance"), kMaxEmission);
      return l;
    }
    if (type == "sphere") {
      only_keys(f, {"type", "center", "radius", "radiance"}, "a sphere light");
      return SphereLight{vec3(f.require("center")), positive_length(f.require("radius")),
                         colour(f.require("radiance"), kMaxEmission)};
    }
    if (type == "sun") {
      only_keys(f, {"type", "direction", "irradiance", "angular_diameter_deg"}, "a sun light");
      SunLight l;
      const YamlField d = f.require("direction");
      l.direction = vec3(d);
      if (!(length(l.direction) > 0.0)) d.fail("must not be zero");
      l.direction = normalize(l.direction);
      l.irradiance = colour(f.require("irradiance"), kMaxEmission);
      if (const auto a = f.find("angular_diameter_deg")) l.angular_diameter_deg = between(*a, 0.0, 90.0);
      return l;
    }
    only_keys(f, {"type", "position", "intensity"}, "a point light");
    return PointLight{vec3(f.require("position")), colour(f.require("intensity"), kMaxEmission)};
  }

  ObjectSpec read_object(const YamlField& f) const {
    f.expect_map();
    const std::string type = one_of(f.require("type"), kObjectTypes, "object type");
    const auto keys = [&](std::vector<std::string> own) {
      own.insert(own.begin(), "type");
      own.insert(own.end(), {"material", "texture"});
      only_keys(f, own, "a " + type + " object");
    };
    ObjectSpec o;
    if (type == "sphere") {
      keys({"center", "radius"});
      o.shape = SphereObject{vec3(f.require("center")), positive_length(f.require("radius"))};
    } else if (type == "mesh") {
      keys({"file", "transform"});
      MeshObject m;
      m.file = existing_file(f.require("file"));
      if (const auto t = f.find("transform")) m.transform = read_transform(*t);
      o.shape = m;
    } else if (type == "lathe") {
      keys({"profile", "segments", "center"});
      o.shape = read_lathe(f);
    } else if (type == "box") {
      keys({"min", "max"});
      BoxObject b{vec3(f.require("min")), {}};
      const YamlField max = f.require("max");
      b.max = vec3(max);
      if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        max.fail("must exceed min on every axis: min [" + fmt(b.min.x) + ", " + fmt(b.min.y) + ", " +
                 fmt(b.min.z) + "], max [" + fmt(b.max.x) + ", " + fmt(b.max.y) + ", " + fmt(b.max.z) + "]");
      o.shape = b;
    } else {
      keys({"corner", "edge_u", "edge_v"});
      QuadObject q;
      read_quad(f, q.corner, q.edge_u, q.edge_v);
      o.shape = q;
    }
    o.material = read_material(f.require("material"));
    if (const auto t = f.find("texture")) o.texture = read_texture(*t);
    return o;
  }

  static LatheObject read_lathe(const YamlField& f) {
    LatheObject l;
    const YamlField profile = f.require("profile");
    profile.expect_sequence(false);
    if (profile.size() < 2)
      profile.fail("needs at least 2 [r, z] pairs, got " + std::to_string(profile.size()));
    for (size_t i = 0; i < profile.size(); ++i) {
      profile[i].number_pair();  // its shape: [r, z]
      const double r = coordinate(profile[i][0]), z = coordinate(profile[i][1]);
      if (r < 0.0) profile[i][0].fail("radius r must be >= 0, got " + fmt(r));
      l.profile.push_back({r, z});
    }
    const auto s = f.find("segments");
    if (s) l.segments = s->integer(3, kMaxLatheQuads);
    const long long quads = static_cast<long long>(l.segments) * (l.profile.size() - 1);
    if (quads > kMaxLatheQuads)
      (s ? *s : profile)
          .fail("segments x profile steps is " + std::to_string(quads) + " quads, more than the " +
                std::to_string(kMaxLatheQuads) + " a lathe may have (about 100 bytes a triangle, two a quad)");
    if (const auto c = f.find("center")) l.center = vec3(*c);
    return l;
  }

  static Transform read_transform(const YamlField& f) {
    f.expect_map();
    only_keys(f, kTransformKeys, "a transform");
    Transform t;
    if (const auto v = f.find("translate")) t.translate = vec3(*v);
    if (const auto v = f.find("rotate_deg")) t.rotate_deg = vec3(*v);
    if (const auto v = f.find("scale")) {
      t.scale = vec3(*v);
      for (size_t i = 0; i < 3; ++i)
        if ((*v)[i].number() == 0.0) (*v)[i].fail("a scale factor must not be zero");
    }
    return t;
  }

  MaterialRef read_material(const YamlField& f) const {
    MaterialRef m;
    m.where = f.location();
    m.field = f.path();
    if (f.is_scalar()) {
      m.catalog_id = catalog_id(f, "material");
      return m;
    }
    if (!f.is_map()) f.fail("expected a quoted catalog id such as \"0221\", or a map with file: or lambert:");
    only_keys(f, kMaterialKeys, "a material");
    const std::vector<std::string> given = f.keys();
    if (given.empty()) f.fail("give exactly one of file: (a material file) or lambert: [r, g, b]");
    if (given.size() > 1)
      throw InputError(f.key_location(given[1]), f.path(), "both file and lambert: give exactly one");
    if (const auto file = f.find("file")) m.file = existing_file(*file);
    if (const auto lambert = f.find("lambert")) m.lambert = colour(*lambert, 1.0);
    return m;
  }

  TextureRef read_texture(const YamlField& f) const {
    f.expect_map();
    only_keys(f, kTextureKeys, "a texture");
    TextureRef t;
    t.file = existing_file(f.require("file"));
    if (const auto s = f.find("scale")) t.scale = positive_length(*s);
    return t;
  }
};

}  // namespace

SceneSpec parse_scene(const std::string& yaml_text, const std::string& path) {
  return Reader(path).read(parse_yaml(yaml_text, path));
}

SceneSpec load_scene_file(const std::string& path) { return parse_scene(read_text_file(path), path); }

std::vector<std::string> scene_input_files(const SceneSpec& spec) {
  std::vector<std::string> files;
  for (const ObjectSpec& o : spec.objects) {
    if (const auto* m = std::get_if<MeshObject>(&o.shape)) files.push_back(m->file);
    if (o.texture) files.push_back(o.texture->file);
  }
  for (const LightSpec& l : spec.lights)
    if (const auto* e = std::get_if<EnvironmentLight>(&l); e && !e->map.empty()) files.push_back(e->map);
  return files;
}

Hash128 scene_content_hash(const SceneSpec& spec) {
  Hasher h;
  h.add(std::string_view(read_text_file(spec.file)));
  for (const std::string& f : scene_input_files(spec)) h.add(std::string_view(read_text_file(f, kMaxDataFileBytes)));
  return h.digest();
}

}  // namespace nefbm
