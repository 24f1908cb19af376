// README.md against what it describes: its tables read on a screen (no line
// far past 120 characters), its library list names every package the set-up
// installs (cmake/bootstrap.sh), and the model's conventions it points at are
// in the repository (docs/model.md).

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_files.h"

namespace nefbm {

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;

// The words of `name=( ... )` in bootstrap.sh, comments left out.
std::vector<std::string> package_list(const std::string& script, const std::string& name) {
  const size_t start = script.find(name + "=(");
  if (start == std::string::npos) return {};
  std::istringstream body(script.substr(start + name.size() + 2, script.find(')', start) - start - name.size() - 2));
  std::vector<std::string> words;
  for (std::string w; body >> w;) words.push_back(w);
  return words;
}

}  // namespace

TEST(Readme, TableLinesFitAScreen) {
  std::istringstream readme(test::read_bytes(kRoot + "/README.md"));
  int lineno = 0;
  for (std::string line; std::getline(readme, line);) {
    ++lineno;
    if (line.rfind('|', 0) == 0) {
      EXPECT_LE(line.size(), 120u) << "README.md:" << lineno << ": " << line;
    }
  }
}

TEST(Readme, LibraryListNamesEveryPackageTheSetUpInstalls) {
  const std::string readme = test::read_bytes(kRoot + "/README.md");
  const size_t start = readme.find("## Libraries");
  ASSERT_NE(start, std::string::npos);
  const std::string section = readme.substr(start, readme.find("\n## ", start + 1) - start);
  const std::string script = test::read_bytes(kRoot + "/cmake/bootstrap.sh");
  for (const char* list : {"nefbm_packages", "nefbm_fuzz_packages", "nefbm_test_packages"}) {
    const std::vector<std::string> packages = package_list(script, list);
    EXPECT_FALSE(packages.empty()) << list;
    for (const std::string& p : packages) EXPECT_NE(section.find("`" + p + "`"), std::string::npos) << list << ": " << p;
  }
}

TEST(Readme, TheModelsConventionsAreInTheRepository) {
  EXPECT_TRUE(std::filesystem::is_regular_file(kRoot + "/docs/model.md"));
  for (const char* doc : {"/README.md", "/configs/materials/README.md"}) {
    const std::string text = test::read_bytes(kRoot + doc);
    EXPECT_NE(text.find("docs/model.md)"), std::string::npos) << doc << " links docs/model.md";
    EXPECT_EQ(text.find("shared/docs"), std::string::npos) << doc << " points outside the repository";
  }
}

}  // namespace nefbm
