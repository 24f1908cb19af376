#include "scene_assembly.h"

#include <cstdio>
#include <filesystem>
#include <limits>

#include "catalog.h"
#include "image/exr_file.h"
#include "image/png_file.h"
#include "io/path_rules.h"
#include "render/obj_mesh.h"

namespace nefbm {

namespace {

// An image's pixels must be finite and in [0, max]: refused naming the file
// and the first pixel that is not (an EXR can hold NaN, Inf and negatives).
std::shared_ptr<const Image> checked(Image image, const std::string& path, double max, const std::string& what) {
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    const double v = image.rgb[i];
    if (v >= 0.0 && v <= max) continue;
    const size_t px = i / 3;
    char buf[160];
    std::snprintf(buf, sizeof buf, "pixel (%zu, %zu) channel %c is %g; %s takes values in [0, %g]",
                  px % static_cast<size_t>(image.width), px / static_cast<size_t>(image.width), "RGB"[i % 3], v,
                  what.c_str(), max);
    throw InputError({path, 0, 0}, "file", buf);
  }
  return std::make_shared<const Image>(std::move(image));
}

std::shared_ptr<const Image> read_texture(const std::string& path) {
  if (has_extension(path, ".exr")) return checked(read_exr_rgb(path), path, std::numeric_limits<float>::max(), "a texture");
  return std::make_shared<const Image>(read_png(path, true));
}

std::shared_ptr<const Image> read_environment_map(const std::string& path) {
  return checked(read_exr_rgb(path), path, kMaxEmission, "an environment map (radiance, W/(sr m^2))");
}

// A mesh's check depends on its transform too (the placed vertices' bounds).
std::string mesh_key(const MeshObject& m) {
  const Transform& t = m.transform;
  char buf[320];
  std::snprintf(buf, sizeof buf, "|%a %a %a|%a %a %a|%a %a %a", t.translate.x, t.translate.y, t.translate.z, t.scale.x,
                t.scale.y, t.scale.z, t.rotate_deg.x, t.rotate_deg.y, t.rotate_deg.z);
  return "mesh " + m.file + buf;
}

std::string format_rgb(const Rgb& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "lambert [%g, %g, %g]", c[0], c[1], c[2]);
  return buf;
}

// The file a tabulated object's material is read from.
std::string material_path(const MaterialRef& ref, const AssemblyOptions& o) {
  if (ref.catalog_id.empty()) return ref.file;
  return shared_catalog(o.catalog_dir).find(ref.catalog_id, ref.where, ref.field).path;
}

std::string material_label(const Material& m, const ChannelResolutions& res) {
  std::string label = m.id() + " " + m.info().name + " at ";
  if (res[0] == res[1] && res[1] == res[2]) return label + res[0].str();
  return label + "R " + res[0].str() + ", G " + res[1].str() + ", B " + res[2].str();
}

// Runs read(), which reads `file`; an InputError in the file gains where the
// scene names it.
template <class Read>
void read_named(const SceneSpec& spec, const std::string& file, Read read) {
  try {
    read();
  } catch (const InputError& e) {
    const auto at = spec.named_at.find(file);
    if (at == spec.named_at.end()) throw;
    throw e.with_note("; the file is named at " + at->second);
  }
}
}  // namespace

std::vector<std::string> material_labels(const SceneSpec& spec, const AssemblyOptions& o) {
  std::vector<std::string> labels;
  std::map<std::string, std::string> by_file;  // each material file read once, however many objects share it
  for (const ObjectSpec& obj : spec.objects) {
    if (obj.material.lambert) {
      labels.push_back(format_rgb(*obj.material.lambert));
      continue;
    }
    const std::string path = material_path(obj.material, o);
    auto it = by_file.find(path);
    if (it == by_file.end()) {
      const Material m = load_material_file(path).material;
      it = by_file.emplace(path, material_label(m, o.resolution_of(m.id()))).first;
    }
    labels.push_back(it->second);
  }
  return labels;
}

std::string materials_header(const std::vector<std::string>& labels) {
  std::string out;
  std::set<std::string> seen;
  for (const std::string& l : labels)
    if (seen.insert(l).second) out += (out.empty() ? "" : "; ") + l;
  return out;
}

void check_scene_files(const SceneSpec& spec, std::set<std::string>& checked_files) {
  // Keyed by role and file: one EXR may be a texture (any finite value) and
  // an environment map (at most kMaxEmission), each checked as such.
  const auto first_time = [&](const std::string& key) { return checked_files.insert(key).second; };
  for (const ObjectSpec& obj : spec.objects) {
    if (obj.texture && first_time("texture " + obj.texture->file))
      read_named(spec, obj.texture->file, [&] { read_texture(obj.texture->file); });
    if (const auto* m = std::get_if<MeshObject>(&obj.shape); m && first_time(mesh_key(*m)))
      read_named(spec, m->file, [&] { load_obj_mesh(*m); });
  }
  for (const LightSpec& l : spec.lights)
    if (const auto* e = std::get_if<EnvironmentLight>(&l); e && !e->map.empty() && first_time("environment " + e->map))
      read_named(spec, e->map, [&] { read_environment_map(e->map); });
}

AssembledScene assemble_scene(const SceneSpec& spec, const AssemblyOptions& o) {
  AssembledScene out;
  out.spec = spec;
  const TableCache cache(o.cache_dir);
  const bool alias = o.alias_maps;
  // By material identity: a material file is read (its references' DHR
  // computed) and tabulated once, however many objects share it.
  struct Built {
    std::shared_ptr<const SurfaceMaterial> material;
    std::string label;
  };
  std::map<std::string, Built> built;
  std::vector<std::shared_ptr<const SurfaceMaterial>> materials;
  std::vector<std::shared_ptr<const Image>> textures;
  std::map<std::string, std::shared_ptr<const Image>> texture_cache;
  for (const ObjectSpec& obj : out.spec.objects) {
    const MaterialRef& ref = obj.material;
    const std::string path = ref.lambert ? "" : material_path(ref, o);
    Built& m = built[ref.lambert ? format_rgb(*ref.lambert) : "file " + path];
    if (!m.material && ref.lambert) {
      m = {std::make_shared<const LambertMaterial>(*ref.lambert), format_rgb(*ref.lambert)};
    } else if (!m.material) {
      const LoadedMaterial lm = load_material_file(path);
      ++out.material_files_read;
      const ChannelResolutions res = o.resolution_of(lm.material.id());
      std::array<TabulatedMaterial::Channel, 3> ch;
      for (int c = 0; c < 3; ++c) {
        const TableArtifact a = cache.get(lm.material, default_channels()[c], res[c], alias);
        ch[c] = {a.table, a.sampler};
        out.table_seconds += a.build_seconds;
        ++(a.table_cached ? out.tables_cached : out.tables_built);
      }
      std::shared_ptr<const ChannelModel> model;
      if (o.values == BrdfValues::model) {
        auto material = std::make_shared<const Material>(lm.material);
        std::array<ReferenceWeights, 3> w;
        for (int c = 0; c < 3; ++c) w[c] = material->weights_for(default_channels()[c]);
        model = std::make_shared<const ChannelModel>(std::move(material), w);
      }
      m = {std::make_shared<const TabulatedMaterial>(std::move(ch), std::move(model)), material_label(lm.material, res)};
    }
    materials.push_back(m.material);
    out.material_names.push_back(m.label);
    std::shared_ptr<const Image> tex;
    if (obj.texture) {
      auto& t = texture_cache[obj.texture->file];
      if (!t) t = read_texture(obj.texture->file);
      tex = t;
    }
    textures.push_back(tex);
  }
  std::shared_ptr<const Image> env_map;
  for (const LightSpec& l : out.spec.lights)
    if (const auto* e = std::get_if<EnvironmentLight>(&l); e && !e->map.empty())
      env_map = read_environment_map(e->map);
  out.scene = std::make_unique<RenderScene>(out.spec, std::move(materials), std::move(textures), env_map);
  return out;
}

}  // namespace nefbm
