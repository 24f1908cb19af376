#include "io/path_rules.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/scene_file.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;

const FileLocation kWhere{"spec.yaml", 3, 7};

// <tmp>/results (the root), <tmp>/outside, and <tmp>/repo holding .git.
struct Tree : test::TempDir {
  fs::path root, outside, repo;
  Tree() : test::TempDir("path_rules") {
    root = fs::path(path) / "results";
    outside = fs::path(path) / "outside";
    repo = fs::path(path) / "repo";
    for (const fs::path& d : {root, outside, repo / ".git", repo / "jobs", repo / "configs/scenes"}) fs::create_directories(d);
  }
  static void touch(const fs::path& p) { std::ofstream(p) << "x\n"; }
};

// f() must throw an InputError at kWhere for `field` whose message contains `says`.
template <class F>
void expect_refused(F&& f, const std::string& field, const std::string& says) {
  try {
    f();
    ADD_FAILURE() << "no InputError (" << says << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
    EXPECT_EQ(e.location().str(), kWhere.str());
    EXPECT_NE(std::string(e.what()).find("spec.yaml:3:7: " + field + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(PathRules, OutputsInsideTheRootAreAcceptedAsGiven) {
  Tree t;
  const fs::path inside = t.root / "job/run/image.exr";  // need not exist yet
  EXPECT_EQ(contained_path(t.root, inside, kWhere, "--out"), inside);
  EXPECT_EQ(contained_path(t.root, t.root, kWhere, "--out"), t.root);
  EXPECT_EQ(contained_path(t.root.string() + "/", t.root / "cache/", kWhere, "--results"), t.root / "cache/");
  // `..` that comes back in is fine: only where the path lands counts.
  EXPECT_NO_THROW(contained_path(t.root, t.root / "a/../b/x.exr", kWhere, "--out"));
}

TEST(PathRules, DotDotLeadingOutOfTheRootIsRefused) {
  Tree t;
  expect_refused([&] { contained_path(t.root, t.root / "../outside/x.exr", kWhere, "--out"); }, "--out",
                 "outside the results root " + t.root.string());
  expect_refused([&] { contained_path(t.root, t.root / "job/../../x.exr", kWhere, "--out"); }, "--out",
                 "resolves to " + (fs::path(t.path) / "x.exr").string());
  // A sibling whose name starts like the root is not inside it.
  expect_refused([&] { contained_path(t.root, t.root.string() + "-other/x.exr", kWhere, "--out"); }, "--out",
                 "outside the results root");
}

TEST(PathRules, AbsoluteOutputsAreHeldToTheRootToo) {
  Tree t;
  expect_refused([&] { contained_path(t.root, t.outside / "x.exr", kWhere, "--out"); }, "--out", "outside the results root");
  expect_refused([&] { contained_path(t.root, "/x.exr", kWhere, "--out"); }, "--out", "outside the results root");
  // Relative candidates are relative to the working directory, as on the command line.
  const fs::path cwd = fs::current_path();
  fs::current_path(t.path);
  EXPECT_NO_THROW(contained_path("results", "results/x.exr", kWhere, "--out"));
  EXPECT_THROW(contained_path("results", "x.exr", kWhere, "--out"), InputError);
  fs::current_path(cwd);
}

TEST(PathRules, SymbolicLinksAreFollowedBeforeTheCheck) {
  Tree t;
  // A link inside the root that leads out: refused, also for files not yet there.
  fs::create_directory_symlink(t.outside, t.root / "escape");
  expect_refused([&] { contained_path(t.root, t.root / "escape/x.exr", kWhere, "--out"); }, "--out",
                 "resolves to " + (t.outside / "x.exr").string());
  expect_refused([&] { contained_path(t.root, t.root / "escape", kWhere, "--results"); }, "--results",
                 "outside the results root");
  // A link to a file outside: writing through it would land outside.
  Tree::touch(t.outside / "target.exr");
  fs::create_symlink(t.outside / "target.exr", t.root / "file.exr");
  expect_refused([&] { contained_path(t.root, t.root / "file.exr", kWhere, "--out"); }, "--out", "outside the results root");
  // A link inside that stays inside is accepted.
  fs::create_directories(t.root / "real");
  fs::create_directory_symlink("real", t.root / "alias");
  EXPECT_EQ(contained_path(t.root, t.root / "alias/x.exr", kWhere, "--out"), t.root / "alias/x.exr");
  // The root itself may be a link: it is resolved the same way.
  fs::create_directory_symlink(t.root, fs::path(t.path) / "root-link");
  EXPECT_NO_THROW(contained_path(fs::path(t.path) / "root-link", t.root / "x.exr", kWhere, "--out"));
  EXPECT_NO_THROW(contained_path(t.root, fs::path(t.path) / "root-link/x.exr", kWhere, "--out"));
  // A loop cannot be resolved: bad input, not a filesystem_error.
  fs::create_directory_symlink("loop", t.root / "loop");
  expect_refused([&] { contained_path(t.root, t.root / "loop/x.exr", kWhere, "--out"); }, "--out", "cannot resolve");
}

TEST(PathRules, SpecRepositoryIsTheNearestFolderWithGit) {
  Tree t;
  EXPECT_EQ(spec_repository(t.repo / "configs/scenes"), resolved_path(t.repo, kWhere, ""));
  EXPECT_EQ(spec_repository(t.repo), resolved_path(t.repo, kWhere, ""));
  EXPECT_TRUE(spec_repository(t.outside).empty());
  // A worktree's .git is a file.
  fs::create_directories(t.repo / "sub/deeper");
  Tree::touch(t.repo / "sub/.git");
  EXPECT_EQ(spec_repository(t.repo / "sub/deeper"), resolved_path(t.repo / "sub", kWhere, ""));
}

TEST(PathRules, SpecPathsResolveAgainstTheSpecsFolderWithinItsRepository) {
  Tree t;
  const fs::path jobs = t.repo / "jobs";
  // Relative: against the spec's folder, returned as joined (not canonicalized).
  EXPECT_EQ(spec_input_path(jobs, "a.yaml", kWhere, "scenes[0].scene"), jobs / "a.yaml");
  // `..` within the repository: the shipped layout, jobs/../configs/scenes.
  EXPECT_EQ(spec_input_path(jobs, "../configs/scenes/s.yaml", kWhere, "scenes[0].scene"),
            jobs / "../configs/scenes/s.yaml");
  // `..` out of the repository: refused, naming the rule.
  expect_refused([&] { spec_input_path(jobs, "../../outside/s.yaml", kWhere, "scenes[0].scene"); }, "scenes[0].scene",
                 "outside the spec's repository " + resolved_path(t.repo, kWhere, "").string());
  // A symbolic link inside the repository that leads out: refused.
  fs::create_directory_symlink(t.outside, t.repo / "configs/elsewhere");
  expect_refused([&] { spec_input_path(t.repo / "configs/scenes", "../elsewhere/m.obj", kWhere, "objects[0].file"); },
                 "objects[0].file", "resolves to " + (t.outside / "m.obj").string());
  // One that stays inside: accepted.
  fs::create_directory_symlink("scenes", t.repo / "configs/scenes-link");
  EXPECT_NO_THROW(spec_input_path(jobs, "../configs/scenes-link/s.yaml", kWhere, "scenes[0].scene"));
  // An absolute path is taken as written, wherever it leads.
  const fs::path abs = t.outside / "abs.obj";
  EXPECT_EQ(spec_input_path(jobs, abs.string(), kWhere, "objects[0].file"), abs);
  // Outside any repository there is no tree to stay in.
  EXPECT_EQ(spec_input_path(t.outside, "../repo/x", kWhere, "f"), t.outside / "../repo/x");
  expect_refused([&] { spec_input_path(jobs, "", kWhere, "scenes[0].scene"); }, "scenes[0].scene", "must not be empty");
}

TEST(PathRules, ScenePathsFollowTheRuleWithTheirLine) {
  Tree t;
  Tree::touch(t.outside / "m.obj");
  const fs::path scene = t.repo / "configs/scenes/s.yaml";
  const std::string text = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                           "objects:\n  - {type: mesh, file: ../../../outside/m.obj, material: {lambert: [1, 1, 1]}}\n";
  try {
    parse_scene(text, scene.string());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "objects[0].file");
    EXPECT_EQ(e.location().line, 4);
    EXPECT_NE(std::string(e.what()).find("outside the spec's repository"), std::string::npos) << e.what();
  }
  // The same file by its absolute path is accepted.
  std::string abs = text;
  abs.replace(abs.find("../../../outside/m.obj"), 22, (t.outside / "m.obj").string());
  EXPECT_NO_THROW(parse_scene(abs, scene.string()));
}

TEST(PathRules, FolderNamesArePlain) {
  for (const char* ok : {"a", "run-1", "20240101-000000", "..a", "a.."}) EXPECT_NO_THROW(require_plain_name(ok, kWhere, "--run-id"));
  for (const char* bad : {"", ".", "..", "a/b", "/", "../x"})
    expect_refused([&] { require_plain_name(bad, kWhere, "--run-id"); }, "--run-id", "must be a plain name");
  // A name longer than a folder name may be is refused up front, not when
  // the run creates its folder.
  EXPECT_NO_THROW(require_plain_name(std::string(kMaxNameBytes, 'r'), kWhere, "--run-id"));
  expect_refused([&] { require_plain_name(std::string(kMaxNameBytes + 1, 'r'), kWhere, "--run-id"); }, "--run-id",
                 "has 65 characters; at most 64");
}

// A named output that can only name a folder is refused before any work: a
// trailing '/', '.' or '..'.
TEST(PathRules, ANamedOutputFileMustNameAFile) {
  Tree t;
  for (const fs::path& folder : {t.root / "job/", t.root / "job/.", t.root / "job/..", t.root / ""})
    expect_refused([&] { named_output_file_path(folder, kWhere, "--out"); }, "--out", "names a folder; give a file name");
}

// A file named on the command line (render or tabulate --out) goes where it is named, the
// results root or not, but only into a folder that exists, and only as a file.
TEST(PathRules, ANamedOutputFileGoesWhereItIsNamedIntoAnExistingFolder) {
  Tree t;
  for (const fs::path& ok : {t.outside / "x.exr", t.root / "x.exr", t.outside / "sub/../y.exr"})
    EXPECT_EQ(named_output_file_path(ok, kWhere, "--out"), ok);
  Tree::touch(t.outside / "old.exr");  // an existing file is replaced
  EXPECT_NO_THROW(named_output_file_path(t.outside / "old.exr", kWhere, "--out"));
  expect_refused([&] { named_output_file_path(t.outside / "new/x.exr", kWhere, "--out"); }, "--out",
                 "the folder " + (t.outside / "new").string() + " does not exist");
  expect_refused([&] { named_output_file_path(t.outside / "old.exr/x.exr", kWhere, "--out"); }, "--out", "is not a folder");
  for (const fs::path& folder : {t.outside / "new/", t.outside / ".", t.outside / "job/.."})
    expect_refused([&] { named_output_file_path(folder, kWhere, "--out"); }, "--out", "names a folder; give a file name");
  expect_refused([&] { named_output_file_path(t.outside, kWhere, "--out"); }, "--out", "is a folder");
  EXPECT_FALSE(fs::exists(t.outside / "new"));
}

TEST(PathRules, AnExtensionIsMatchedInAnyCase) {
  for (const char* p : {"a.exr", "dir.x/a.EXR", "a.Exr"}) EXPECT_TRUE(has_extension(p, ".exr")) << p;
  for (const char* p : {"a.exr.png", "exr", "a.ex", "dir.exr/a", "a.exrx"}) EXPECT_FALSE(has_extension(p, ".exr")) << p;
}

}  // namespace nefbm
