// cmake/bootstrap.sh's nefbm_build, which ./nefbm and tests/run call, on a
// one-file project: a first build says what it does and roughly how long it
// takes; on a terminal the step being built is shown as it goes, and
// otherwise nothing more is said; a failed build shows its log's tail.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;

struct Project : test::TempDir {
  Project() : test::TempDir("bootstrap") {
    fs::create_directories(path + "/core");
    std::ofstream(path + "/CMakeLists.txt") << "cmake_minimum_required(VERSION 3.25)\nproject(t LANGUAGES CXX)\n"
                                               "add_executable(t core/main.cpp)\n";
    source("int main() { return 0; }\n");
  }
  void source(const std::string& text) const { std::ofstream(path + "/core/main.cpp") << text; }
  // nefbm_build on the project, its stderr a terminal (through script(1)) or a file.
  test::CommandResult build(bool terminal) const {
    const std::string body = ". " + std::string(NEFBM_SOURCE_DIR) + "/cmake/bootstrap.sh && NEFBM_ROOT=" + path +
                             " && nefbm_build " + path + "/build";
    if (!terminal) return test::run_shell("bash -c '" + body + "'");
    return test::run_shell("script -qec \"bash -c '" + body + "'\" /dev/null");  // script merges both streams
  }
};

}  // namespace

TEST(Bootstrap, AFirstBuildSaysWhatItDoesAndHowLong) {
  const Project p;
  const auto first = p.build(false);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("nefbm: first build in " + p.path + "/build: configuring, then compiling 1 C++ files; roughly 1 minutes"),
            std::string::npos)
      << first.err;
  EXPECT_NE(first.err.find("full log in " + p.path + "/build/build.log"), std::string::npos) << first.err;
  EXPECT_EQ(first.err.find("Building"), std::string::npos) << first.err;  // no progress into a file
  EXPECT_TRUE(first.out.empty()) << first.out;
  // Nothing to do: nothing said.
  const auto again = p.build(false);
  EXPECT_EQ(again.status, 0);
  EXPECT_TRUE(again.err.empty()) << again.err;
}

TEST(Bootstrap, ATerminalSeesTheStepBeingBuilt) {
  const Project p;
  const auto r = p.build(true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("nefbm: first build in "), std::string::npos) << r.out;
  // One line kept up to date: a carriage return and erase-line before each step.
  EXPECT_NE(r.out.find("\r\033[K[ 50%] core/main.cpp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Linking CXX executable t"), std::string::npos) << r.out;
  // Nothing to do: the terminal sees nothing either.
  const auto again = p.build(true);
  EXPECT_EQ(again.status, 0);
  EXPECT_TRUE(again.out.empty()) << again.out;
}

TEST(Bootstrap, AFailedBuildShowsTheLogsTail) {
  const Project p;
  ASSERT_EQ(p.build(false).status, 0);
  p.source("int main() { return undeclared_name; }\n");
  for (const bool terminal : {false, true}) {
    const auto r = p.build(terminal);
    const std::string said = terminal ? r.out : r.err;
    EXPECT_EQ(r.status, 1) << said;
    EXPECT_NE(said.find("undeclared_name"), std::string::npos) << said;
    EXPECT_NE(said.find("nefbm: build failed, full log in " + p.path + "/build/build.log"), std::string::npos) << said;
  }
}

}  // namespace nefbm
