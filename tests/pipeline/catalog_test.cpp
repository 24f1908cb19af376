// The shipped catalog: coverage the issue asks for, through `nefbm materials`.

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "catalog.h"
#include "measurement_file.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using json = nlohmann::json;

TEST(Catalog, ListsAtLeast24MaterialsInAllTwelveCategories) {
  const auto r = test::run_nefbm("materials --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json list = json::parse(r.out);
  EXPECT_GE(list.size(), 24u);
  std::map<std::string, int> per_category;
  std::set<std::string> names;
  for (const json& m : list) {
    ASSERT_TRUE(m.contains("id") && m.contains("name") && m.contains("category"));
    ++per_category[m["category"].get<std::string>()];
    names.insert(m["name"].get<std::string>());
  }
  for (const std::string& c : nef_categories()) EXPECT_GE(per_category[c], 2) << c;
  for (const char* n : {"Bare Construction Lumber", "Gloss Paint on Metal", "Scored Aluminum", "Cement",
                        "Weathered Concrete", "Red Dirt", "Fine Metallic Flake Paint", "Coarse Metallic Flake Paint"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(Catalog, EveryMaterialIsSourcedAndHonestAboutItsParameters) {
  const Catalog catalog(std::string(NEFBM_SOURCE_DIR) + "/configs/materials");
  for (const CatalogEntry& e : catalog.entries()) {
    const LoadedMaterial lm = load_material_file(e.path);
    const Material& m = lm.material;
    EXPECT_TRUE(lm.warnings.empty()) << e.path << ": " << (lm.warnings.empty() ? "" : lm.warnings[0]);
    std::string source;
    for (const auto& [k, v] : m.info().extra)
      if (k == "source") source = v;
    EXPECT_FALSE(source.empty()) << e.path << " has no source";
    // Either representative parameters, said so, or fitted by nefbm fit to
    // measurement files shipped in configs/measurements/ (issue 28), with one
    // reference for each wavelength they measure.
    const bool fitted = source.find("fitted_by: nefbm fit") != std::string::npos;
    if (!fitted) EXPECT_NE(source.find("representative"), std::string::npos) << e.path;
    ASSERT_TRUE(m.dhr().has_value()) << e.path;
    EXPECT_LE(m.dhr()->front(), 0.38) << e.path;
    EXPECT_GE(m.dhr()->back(), 0.78) << e.path;
    const auto& s = m.dhr()->samples();
    for (size_t i = 1; i < s.size(); ++i) EXPECT_LE(s[i].first - s[i - 1].first, 0.010 + 1e-9) << e.path;
    if (fitted) {
      const std::string csv = std::filesystem::path(e.path).stem().string() + ".csv";
      EXPECT_NE(source.find(csv), std::string::npos) << e.path;
      std::set<double> wavelengths;
      for (const MeasurementRow& r : read_measurements(std::string(NEFBM_SOURCE_DIR) + "/configs/measurements/" + csv).rows)
        wavelengths.insert(r.wavelength_um);
      EXPECT_EQ(m.references().size(), wavelengths.size()) << e.path;
    } else if (e.category == "metal" || e.category == "paint") {
      EXPECT_GE(m.references().size(), 3u) << e.path;
    }
    // The catalog id is the file's own.
    EXPECT_EQ(&catalog.find(e.id, {"test", 1, 1}, "id"), &e);
  }
}

// Output folders are named <scene>-<id>: an id that is not a plain name is
// refused where it is written, whether the catalog, a job or a material
// file reads it, and nothing is written anywhere.
TEST(Catalog, AnIdThatIsNotAPlainNameIsRefusedAtItsLine) {
  const test::TempDir d("catalog_id");
  const std::string good = test::read_bytes(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0221-red-dirt.yaml");
  const size_t at = good.find("id: \"0221\"");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(good.begin(), good.begin() + static_cast<long>(at), '\n'));
  for (const std::string id : {"../../escaped", "a/b", ".", "..", "tab\there"}) {
    std::filesystem::remove_all(d.path + "/catalog");
    std::filesystem::create_directories(d.path + "/catalog");
    std::string text = good;
    text.replace(at, std::string("id: \"0221\"").size(), "id: \"" + (id == "tab\there" ? std::string("tab\\there") : id) + "\"");
    const std::string file = d.path + "/catalog/x.yaml";
    test::write_bytes(file, text);
    const std::string where = file + ":" + std::to_string(line) + ":5: id: the catalog id (output folders are named <scene>-<id>) '" +
                              (id == "tab\there" ? std::string("tab\\x09here") : id) + "' names a folder";  // shown escaped
    const auto listed = test::run_nefbm("--catalog " + d.path + "/catalog materials");
    EXPECT_EQ(listed.status, 2) << id;
    EXPECT_NE(listed.err.find(where), std::string::npos) << id << ": " << listed.err;
    const auto evaluated = test::run_nefbm("eval --material " + file + " --channel G --theta-i 10 --theta-r 10 --phi 180");
    EXPECT_EQ(evaluated.status, 2) << id;
    EXPECT_NE(evaluated.err.find(where), std::string::npos) << id << ": " << evaluated.err;
  }
  // Through a job rendering every catalog material: refused before any work.
  test::write_bytes(d.path + "/job.yaml", "job: j\nscenes:\n  - scene: " + std::string(NEFBM_SOURCE_DIR) +
                                              "/configs/scenes/furnace.yaml\n    spp: 1\n    for_each_material: all\n");
  const auto run = test::run_nefbm("--catalog " + d.path + "/catalog --results " + d.path + "/results run " + d.path + "/job.yaml");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_FALSE(std::filesystem::exists(d.path + "/results"));
}

// A catalog entry the system cannot look up (a symbolic-link loop) is bad
// input named by its path, not an internal error; so is a catalog folder
// that is itself a loop.
TEST(Catalog, ASymbolicLinkLoopIsBadInputNamingIt) {
  namespace fs = std::filesystem;
  const test::TempDir d("catalog_loop");
  fs::create_directories(d.path + "/catalog");
  fs::copy_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0221-red-dirt.yaml", d.path + "/catalog/0221.yaml");
  fs::create_symlink("loop.yaml", d.path + "/catalog/loop.yaml");
  const auto listed = test::run_nefbm("--catalog " + d.path + "/catalog materials");
  EXPECT_EQ(listed.status, 2) << listed.err;
  EXPECT_NE(listed.err.find(d.path + "/catalog/loop.yaml: catalog: cannot be read: Too many levels of symbolic links"),
            std::string::npos)
      << listed.err;
  EXPECT_EQ(listed.err.find("internal error"), std::string::npos) << listed.err;
  fs::create_directory_symlink("self", d.path + "/self");
  const auto self = test::run_nefbm("--catalog " + d.path + "/self materials");
  EXPECT_EQ(self.status, 2) << self.err;
  EXPECT_EQ(self.err.find("internal error"), std::string::npos) << self.err;
}

}  // namespace nefbm
