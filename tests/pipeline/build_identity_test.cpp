// The build's identity (pipeline/build_identity.h) as cmake/build_identity.cmake
// makes it: from a source tree's bytes, changed by any edit, and the
// generated file left alone (its time too, so nothing recompiles) when
// nothing changed.

#include "build_identity.h"

#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;

// Runs the script over `tree`, writing `out`; returns the identity it wrote.
std::string identity_of(const std::string& tree, const std::string& out) {
  const auto r = test::run_shell("cmake -DSOURCE_DIR=" + tree + " -DOUTPUT=" + out +
                                 " -DVERSION=9.9.9 '-DCOMPILER=GNU 12' -DBUILD_TYPE=Release -DSANITIZE= -P " +
                                 NEFBM_SOURCE_DIR + "/cmake/build_identity.cmake");
  EXPECT_EQ(r.status, 0) << r.err;
  std::smatch m;
  const std::string text = test::read_bytes(out);
  static const std::regex id(R"re(build_identity\(\) \{ return "([0-9a-f]{16})"; \})re");
  return std::regex_search(text, m, id) ? m[1].str() : "";
}

}  // namespace

TEST(BuildIdentity, AnEditChangesItAndNothingElseRewritesIt) {
  test::TempDir d("build_identity");
  const std::string tree = d.path + "/src", out = d.path + "/build_identity.cpp";
  fs::create_directories(tree + "/core/model");
  fs::create_directories(tree + "/pipeline");
  test::write_bytes(tree + "/CMakeLists.txt", "project(x)\n");
  test::write_bytes(tree + "/core/model/a.cpp", "int a() { return 1; }\n");
  test::write_bytes(tree + "/pipeline/b.h", "#pragma once\n");
  const std::string first = identity_of(tree, out);
  ASSERT_EQ(first.size(), 16u);
  const auto written = fs::last_write_time(out);
  EXPECT_EQ(identity_of(tree, out), first);
  EXPECT_EQ(fs::last_write_time(out), written) << "rewritten with nothing changed";
  test::write_bytes(tree + "/core/model/a.cpp", "int a() { return 2; }\n");
  const std::string edited = identity_of(tree, out);
  EXPECT_NE(edited, first);
  test::write_bytes(tree + "/pipeline/c.cpp", "\n");  // a new file counts too
  const std::string added = identity_of(tree, out);
  EXPECT_NE(added, edited);
  test::write_bytes(tree + "/README.md", "docs\n");  // outside core/ and pipeline/: no code
  EXPECT_EQ(identity_of(tree, out), added);
}

TEST(BuildIdentity, TheBinaryAndTheManifestSayTheOneItWasBuiltWith) {
  EXPECT_EQ(build_identity().size(), 16u);
  const auto r = test::run_nefbm("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "nefbm " + std::string(build_version()) + " (build " + std::string(build_identity()) + ")\n");
}

}  // namespace nefbm
