#pragma once
// The material catalog: every material file in one folder (configs/materials/
// by default), found by id. Loading reads each file's id, name and category
// (a duplicate id or a file without them is refused with its file and line);
// a material is read and checked whole when it is used.

#include <string>
#include <vector>

#include "io/material_file.h"
#include "util/error.h"

namespace nefbm {

struct CatalogEntry {
  std::string id, name, category, path;
};

class Catalog {
 public:
  // Reads every *.yaml file of `dir` (sorted by file name).
  explicit Catalog(const std::string& dir);

  const std::vector<CatalogEntry>& entries() const { return entries_; }
  const std::string& dir() const { return dir_; }

  // The entry with this id; an InputError at `where` (the reference to it)
  // naming `field` when there is none.
  const CatalogEntry& find(const std::string& id, const FileLocation& where, const std::string& field) const;

 private:
  std::string dir_;
  std::vector<CatalogEntry> entries_;
};

// The catalog of `dir`, read once per process (a run consults it from many
// places and threads; the folder does not change under a run). Locked.
const Catalog& shared_catalog(const std::string& dir);

// The folder used when none is given: $NEFBM_CATALOG; else, for an installed
// binary, the catalog installed with it (<prefix>/share/nefbm/configs/materials,
// found relative to the executable, so the prefix may move); else the source
// tree's configs/materials.
std::string default_catalog_dir();

// --material PATH|ID: an existing file, or anything with a '/' or ending in
// .yaml, is a path; otherwise a catalog id.
LoadedMaterial resolve_material(const std::string& path_or_id, const std::string& catalog_dir,
                                const std::string& option = "--material");  // named in an unknown id's message

}  // namespace nefbm
