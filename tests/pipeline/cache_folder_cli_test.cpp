// The cache folder through the real binary: every command that writes
// <results>/cache refuses one that `..` or a link named cache leads out of
// the results root, with exit status 2 and a message naming both paths, and
// writes nothing there (GlobalOptions::cache_dir, pipeline/cli/commands.h).

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using test::run_nefbm;

namespace fs = std::filesystem;

TEST(CacheFolderCli, ACacheLinkLeadingOutOfTheResultsRootIsRefused) {
  test::SpecDir d("cache_folder_cli");
  const std::string results = d.path + "/results", elsewhere = d.path + "/elsewhere";
  fs::create_directories(results);
  fs::create_directories(elsewhere);
  fs::create_directory_symlink(elsewhere, results + "/cache");
  const std::string scene = d.write("lambert.yaml",
                                    "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                    "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                                    "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  for (const std::string& command :
       {std::string("energy --material 0221 --channel G --theta-i 0,60 --table 4x4x8 --samples 64"),
        std::string("tabulate --material 0221 --channel G --resolution 4x4x8"),
        "render " + scene + " --spp 1 --out " + results + "/x.exr"}) {
    const auto r = run_nefbm("--results " + results + " " + command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find("<command line>: --results: " + results + "/cache resolves to " + elsewhere +
                         ", outside the results root " + results),
              std::string::npos)
        << command << "\n" << r.err;
    EXPECT_EQ(r.out, "") << command << ": output before the refusal";
  }
  EXPECT_TRUE(fs::is_empty(elsewhere));
  // A dangling link (a write would create its target), and a root written with `..`.
  fs::remove(results + "/cache");
  fs::create_directory_symlink(elsewhere + "/new", results + "/cache");
  const auto dangling = run_nefbm("--results " + results + "/../results energy --material 0221 --channel G --table 4x4x8");
  EXPECT_EQ(dangling.status, 2) << dangling.err;
  EXPECT_NE(dangling.err.find("/cache resolves to " + elsewhere + "/new, outside the results root " + results),
            std::string::npos)
      << dangling.err;
  // Without --table, energy needs no cache, so nothing to refuse.
  EXPECT_EQ(run_nefbm("--results " + results + " energy --material 0221 --channel G --theta-i 0").status, 0);
  EXPECT_TRUE(fs::is_empty(elsewhere));
}

// A plain file where a command would make a folder (the cache, a job's
// folder) is refused up front with exit status 2, not found out by the first
// write (exit 1).
TEST(CacheFolderCli, APlainFileWhereAFolderGoesIsRefusedBeforeAnyWork) {
  test::SpecDir d("cache_folder_file");
  const std::string results = d.path + "/results";
  fs::create_directories(results);
  std::ofstream(results + "/cache") << "";
  const auto tab = run_nefbm("--results " + results + " tabulate --material 0221 --channel G --resolution 4x4x8");
  EXPECT_EQ(tab.status, 2) << tab.err;
  EXPECT_NE(tab.err.find("--results: " + results + "/cache is not a folder"), std::string::npos) << tab.err;
  fs::remove(results + "/cache");
  const std::string job = d.write("j.yaml", "job: j\nmaterials:\n  - id: \"0221\"\n    resolution: 4x4x8\nscenes: []\nreports: [energy]\n");
  std::ofstream(results + "/j") << "";
  const auto run = run_nefbm("--results " + results + " run " + job);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--results: " + results + "/j is not a folder"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(results + "/cache"));  // nothing was built
}

}  // namespace nefbm
