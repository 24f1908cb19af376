#include "catalog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/yaml_field.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace nefbm {

std::string default_catalog_dir() {
  if (const char* env = std::getenv("NEFBM_CATALOG"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / NEFBM_INSTALLED_CATALOG).lexically_normal();
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return std::string(NEFBM_SOURCE_DIR) + "/configs/materials";
}

Catalog::Catalog(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError({dir, 0, 0}, "catalog", "not a folder");
  std::vector<fs::path> files;
  // With error codes: an entry the system cannot look up (a symbolic link
  // loop, a dangling link, no permission) is bad input named by its path.
  auto it = fs::directory_iterator(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".yaml") continue;
    std::error_code status;
    const bool regular = it->is_regular_file(status);
    if (status) throw InputError({it->path().string(), 0, 0}, "catalog", "cannot be read: " + status.message());
    if (regular) files.push_back(it->path());
  }
  if (ec) throw InputError({dir, 0, 0}, "catalog", "cannot be listed: " + ec.message());
  std::sort(files.begin(), files.end());
  // Only what a listing needs is read here (a full load computes each
  // reference's DHR); a material is loaded and checked whole when it is used.
  for (const fs::path& f : files) {
    const YamlField root = load_yaml_file(f.string());
    if (!root.is_map()) root.fail("a material file must be a mapping (id, name, category, reference, ...)");
    const YamlField id = root.require("id");
    CatalogEntry entry{catalog_id(id, "id"), root.require("name").text(), root.require("category").text(), f.string()};
    for (const CatalogEntry& e : entries_)
      if (e.id == entry.id) id.fail("duplicate id \"" + entry.id + "\", also in " + e.path);
    entries_.push_back(std::move(entry));
  }
}

const CatalogEntry& Catalog::find(const std::string& id, const FileLocation& where, const std::string& field) const {
  for (const CatalogEntry& e : entries_)
    if (e.id == id) return e;
  // Every id it resembles, not the first: "022" is one edit from both 0202 and 0221.
  std::vector<std::string> like;
  for (const CatalogEntry& e : entries_)
    if (resembles(id, {e.id})) like.push_back(e.id);
  std::string hint;
  for (size_t i = 0; i < like.size() && i < 4; ++i)
    hint += (i == 0 ? "; did you mean " : i + 1 == std::min<size_t>(like.size(), 4) ? " or " : ", ") + like[i];
  if (!hint.empty()) hint += "?";
  throw InputError(where, field,
                   "no material with id \"" + id + "\" in the catalog " + dir_ + " (nefbm materials lists them)" + hint);
}

const Catalog& shared_catalog(const std::string& dir) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const Catalog>> catalogs;
  std::lock_guard<std::mutex> lock(mutex);
  auto& c = catalogs[dir];
  if (!c) c = std::make_unique<const Catalog>(dir);
  return *c;
}

LoadedMaterial resolve_material(const std::string& path_or_id, const std::string& catalog_dir, const std::string& option) {
  std::error_code ec;
  const bool looks_like_path = path_or_id.find('/') != std::string::npos ||
                               fs::path(path_or_id).extension() == ".yaml" ||
                               fs::is_regular_file(path_or_id, ec);
  if (looks_like_path) return load_material_file(path_or_id);
  return load_material_file(shared_catalog(catalog_dir).find(path_or_id, {"<command line>", 0, 0}, option).path);
}

}  // namespace nefbm
