#include "scene_assembly.h"

#include <filesystem>

#include "catalog.h"
#include "image/exr_file.h"
#include "image/png_file.h"

namespace nefbm {

namespace {

std::shared_ptr<const Image> read_texture(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".exr") return std::make_shared<const Image>(read_exr_rgb(path));
  return std::make_shared<const Image>(read_png(path, true));
}

std::string format_rgb(const Rgb& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "lambert [%g, %g, %g]", c[0], c[1], c[2]);
  return buf;
}

}  // namespace

AssembledScene assemble_scene(const SceneSpec& spec, const AssemblyOptions& o) {
  AssembledScene out;
  out.spec = spec;
  const TableCache cache(o.cache_dir);
  const bool alias = o.alias_maps;
  std::map<std::string, std::shared_ptr<const SurfaceMaterial>> built;  // by material identity
  std::vector<std::shared_ptr<const SurfaceMaterial>> materials;
  std::vector<std::shared_ptr<const Image>> textures;
  std::map<std::string, std::shared_ptr<const Image>> texture_cache;
  for (const ObjectSpec& obj : out.spec.objects) {
    const MaterialRef& ref = obj.material;
    if (ref.lambert) {
      const std::string key = format_rgb(*ref.lambert);
      auto& m = built[key];
      if (!m) m = std::make_shared<const LambertMaterial>(*ref.lambert);
      materials.push_back(m);
      out.material_names.push_back(key);
    } else {
      std::string path = ref.file;
      if (!ref.catalog_id.empty()) {
        try {
          path = shared_catalog(o.catalog_dir).find(ref.catalog_id, "material").path;
        } catch (const InputError& e) {
          throw InputError(ref.where, "material", "no material with id \"" + ref.catalog_id + "\" in the catalog");
        }
      }
      auto& m = built[path];
      const LoadedMaterial lm = load_material_file(path);
      if (!m) {
        const ChannelResolutions res = o.resolution_of(lm.material.id());
        std::array<TabulatedMaterial::Channel, 3> ch;
        for (int c = 0; c < 3; ++c) {
          const TableArtifact a = cache.get(lm.material, default_channels()[c], res[c], alias);
          ch[c] = {a.table, a.sampler};
          out.table_seconds += a.build_seconds;
          ++(a.table_cached ? out.tables_cached : out.tables_built);
        }
        m = std::make_shared<const TabulatedMaterial>(std::move(ch));
      }
      materials.push_back(m);
      out.material_names.push_back(lm.material.id() + " " + lm.material.info().name);
    }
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
      env_map = std::make_shared<const Image>(read_exr_rgb(e->map));
  out.scene = std::make_unique<RenderScene>(out.spec, std::move(materials), std::move(textures), env_map);
  return out;
}

}  // namespace nefbm
