// The path rules (io/path_rules.h; jobs/README.md and configs/scenes/README.md,
// "Paths") through the real binary: outputs stay within the results root
// (a file named for render --out goes where it is named), relative spec paths within the spec's repository, folder names are plain;
// a broken rule is exit status 2 with a message naming the place and the rule,
// and nothing is written.

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using test::run_nefbm;

namespace {

namespace fs = std::filesystem;

// <tmp>/results (the root), <tmp>/outside, a Lambertian scene and a job on it.
struct Dir : test::TempDir {
  std::string results, outside;
  Dir() : test::TempDir("path_rules_cli") {
    results = path + "/results";
    outside = path + "/outside";
    fs::create_directories(results);
    fs::create_directories(outside);
    write("lambert.yaml", kScene);
    write("job.yaml", "job: small\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n");
  }
  static constexpr const char* kScene =
      "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
      "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
      "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path + "/" + name;
    fs::create_directories(fs::path(p).parent_path());
    std::ofstream(p) << text;
    return p;
  }
  bool outside_empty() const { return fs::is_empty(outside); }
};

// The command must exit 2 with every one of `says` in its message.
void expect_refused(const std::string& args, const std::vector<std::string>& says) {
  const auto r = run_nefbm(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  for (const std::string& s : says) EXPECT_NE(r.err.find(s), std::string::npos) << args << "\nwant: " << s << "\ngot: " << r.err;
}

}  // namespace

TEST(PathRulesCli, RunFoldersStayWithinTheResultsRoot) {
  Dir d;
  const std::string job = d.path + "/job.yaml";
  const std::string run = "--results " + d.results + " run " + job;
  // Names that would climb out are refused before anything is written.
  for (const char* id : {"..", ".", "a/b", "../../outside"})
    expect_refused(run + " --run-id '" + id + "'", {"<command line>: --run-id: ", "must be a plain name"});
  expect_refused(run + " --run-id latest", {"--run-id", "latest"});
  for (const char* name : {"..", ".", "../outside", "a/../.."})
    expect_refused("--results " + d.results + " run " + d.write("bad-name.yaml", std::string("job: \"") + name +
                                                                                   "\"\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n") +
                       " --run-id r",
                   {"bad-name.yaml:1:6: job: must be a name"});
  // A job folder that is a symbolic link out of the root.
  fs::create_directory_symlink(d.outside, d.results + "/small");
  expect_refused(run + " --run-id r", {"<command line>: --results: ", "outside the results root", "symbolic links"});
  EXPECT_TRUE(d.outside_empty());
  fs::remove(d.results + "/small");
  // A cache that is a link out of the root.
  fs::create_directory_symlink(d.outside, d.results + "/cache");
  expect_refused(run + " --run-id r", {"--results: ", d.results + "/cache resolves to " + d.outside});
  EXPECT_TRUE(d.outside_empty());
  fs::remove(d.results + "/cache");
  // A link inside the root that stays inside is fine, and so is the root being a link.
  fs::create_directories(d.results + "/real");
  fs::create_directory_symlink("real", d.results + "/small");
  fs::create_directory_symlink(d.results, d.path + "/results-link");
  const auto ok = run_nefbm("--results " + d.path + "/results-link run " + job + " --run-id r");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(d.results + "/real/r/lambert/image.exr"));
  // merge takes <results>/<job>/<run-id>, also with a trailing '/'.
  const auto m = run_nefbm("merge " + d.results + "/small/r/");
  EXPECT_EQ(m.status, 0) << m.err;
  expect_refused("merge " + d.results + "/small/r/..", {"run.json"});
}

TEST(PathRulesCli, RenderOutGoesWhereTheUserNamesIt) {
  Dir d;
  const std::string scene = d.path + "/lambert.yaml";
  const std::string render = "--results " + d.results + " render " + scene + " --spp 1 --out ";
  // A path typed on the command line is the user's choice: honoured outside
  // the results root, and nothing but the image and its preview lands there.
  const auto out = run_nefbm(render + d.outside + "/x.exr");
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_TRUE(fs::exists(d.outside + "/x.exr") && fs::exists(d.outside + "/x.png"));
  EXPECT_EQ(test::files_in(d.outside), 2);
  // Its folder must exist: none is created for it.
  expect_refused(render + d.outside + "/new/x.exr", {"<command line>: --out: ", "the folder " + d.outside + "/new does not exist"});
  EXPECT_FALSE(fs::exists(d.outside + "/new"));
  expect_refused(render + d.outside, {"--out: ", "the image must be a .exr file"});
  fs::create_directories(d.outside + "/dir.exr");
  expect_refused(render + d.outside + "/dir.exr", {"--out: ", "is a folder"});
  // A relative --out is relative to the working directory, like every path on
  // the command line: `--out image.exr` in the current folder.
  // A catalog material's tables still go to the cache under the results root.
  const std::string here = d.path + "/here";
  fs::create_directories(here);
  const std::string dirt = d.write("dirt.yaml", "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                                "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                                                "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: \"0221\"}]\n");
  const int status = std::system(("cd " + here + " && " + NEFBM_BIN + " --results " + d.results + " render " + dirt +
                                  " --spp 1 --table 4x4x8 --out image.exr >/dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(here + "/image.exr") && fs::exists(here + "/image.png"));
  EXPECT_EQ(test::files_in(here), 2);
  EXPECT_GT(test::files_in(d.results + "/cache"), 0);
  const auto ok = run_nefbm(render + d.results + "/sub/../y.exr");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(d.results + "/y.exr") && fs::exists(d.results + "/y.png"));
}

// tabulate --out is typed on the command line too: written where it is named,
// the table alone, into a folder that exists.
TEST(PathRulesCli, TabulateOutGoesWhereTheUserNamesIt) {
  Dir d;
  const std::string tabulate = "--results " + d.results + " tabulate --material 0221 --channel G --resolution 4x4x8 --out ";
  const auto t = run_nefbm(tabulate + d.outside + "/t.table");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_EQ(test::files_in(d.outside), 1);
  EXPECT_TRUE(fs::is_regular_file(d.outside + "/t.table"));
  expect_refused(tabulate + d.outside + "/new/t.table", {"<command line>: --out: ", "the folder " + d.outside + "/new does not exist"});
  EXPECT_FALSE(fs::exists(d.outside + "/new"));
  fs::create_directories(d.outside + "/dir.table");
  expect_refused(tabulate + d.outside + "/dir.table", {"--out: ", "is a folder"});
}

TEST(PathRulesCli, SpecPathsStayWithinTheSpecsRepository) {
  Dir d;
  // A repository: jobs/ and configs/ beside each other, as in this one.
  const std::string repo = d.path + "/repo";
  fs::create_directories(repo + "/.git");
  d.write("repo/configs/scenes/lambert.yaml", Dir::kScene);
  d.write("outside/stray.yaml", Dir::kScene);
  const std::string good = d.write("repo/jobs/good.yaml", "job: good\nscenes:\n  - scene: ../configs/scenes/lambert.yaml\n    spp: 1\n");
  EXPECT_EQ(run_nefbm("validate " + good).status, 0);
  // `..` out of the repository: refused at the field, naming the rule.
  const std::string out = d.write("repo/jobs/out.yaml", "job: out\nscenes:\n  - scene: ../../outside/stray.yaml\n    spp: 1\n");
  expect_refused("validate " + out, {out + ":3:12: scenes[0].scene: ", "outside the spec's repository", "absolute path"});
  // The same file by its absolute path is the author's explicit choice: accepted.
  EXPECT_EQ(run_nefbm("validate " + d.write("repo/jobs/abs.yaml", "job: abs\nscenes:\n  - scene: " + d.outside +
                                                                         "/stray.yaml\n    spp: 1\n"))
                .status,
            0);
  // A symbolic link in the repository that leads out.
  fs::create_directory_symlink(d.outside, repo + "/configs/elsewhere");
  const std::string link = d.write("repo/jobs/link.yaml", "job: link\nscenes:\n  - scene: ../configs/elsewhere/stray.yaml\n    spp: 1\n");
  expect_refused("validate " + link, {link + ":3:12: scenes[0].scene: ", "resolves to " + d.outside + "/stray.yaml"});
  // Inside a scene: a mesh reached by `..` out of the repository, refused with the scene's line.
  d.write("outside/m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string scene = d.write("repo/configs/scenes/mesh.yaml",
                                    "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                    "objects:\n  - {type: mesh, file: ../../../outside/m.obj, material: {lambert: [1, 1, 1]}}\n");
  const std::string mesh_job = d.write("repo/jobs/mesh.yaml", "job: mesh\nscenes:\n  - scene: ../configs/scenes/mesh.yaml\n    spp: 1\n");
  expect_refused("validate " + mesh_job,
                 {repo + "/configs/scenes/mesh.yaml:4:24: objects[0].file: ", "outside the spec's repository"});
  expect_refused("--results " + d.results + " render " + scene + " --spp 1 --out " + d.results + "/m.exr",
                 {scene + ":4:", "objects[0].file: "});
  // A scene whose name cannot be a folder.
  const std::string dots = d.write("...yaml", Dir::kScene);
  expect_refused("validate " + d.write("dots.yaml", "job: dots\nscenes:\n  - scene: " + dots + "\n    spp: 1\n"),
                 {"dots.yaml:3:12: scenes[0].scene: ", "('..'), names its output folder"});
}

// A symbolic link put below the results root after the checks (at a
// scene's folder, the reports folder, a cache kind's folder) fails the run
// with its name (exit 1), and nothing appears where it points.
TEST(PathRulesCli, NoWriteFollowsALinkOutOfTheResultsRootAtAnyDepth) {
  Dir d;
  d.write("report-job.yaml", "job: small\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n"
                             "reports:\n  - kind: stability\n");
  for (const std::string level : {"small/r/lambert", "small/r/reports", "cache/tile", "cache/report"}) {
    fs::remove_all(d.results);
    fs::create_directories(fs::path(d.results + "/" + level).parent_path());
    fs::create_directory_symlink(d.outside, d.results + "/" + level);
    const auto r = run_nefbm("--results " + d.results + " run " + d.path + "/report-job.yaml --run-id r");
    EXPECT_EQ(r.status, 1) << level << "\n" << r.err;
    EXPECT_NE(r.err.find(d.results + "/" + level + " is a symbolic link leading out of the results root"), std::string::npos)
        << level << "\n" << r.err;
    EXPECT_TRUE(d.outside_empty()) << level;
  }
}

// Names the results layout uses itself, and run ids no tool reads as a name.
TEST(PathRulesCli, NamesThatCollideWithTheLayoutAreRefused) {
  Dir d;
  expect_refused("validate " + d.write("cache-job.yaml", "job: cache\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n"),
                 {"cache-job.yaml:1:6: job: ", "'cache' is the name of the results' own cache folder"});
  for (const char* name : {"reports", "budget", "slurm"}) {
    expect_refused("validate " + d.write("named.yaml", std::string("job: j\nscenes:\n  - scene: lambert.yaml\n    name: ") +
                                                          name + "\n    spp: 1\n"),
                   {"named.yaml:4:11: scenes[0].name: ", std::string("'") + name + "' is the name of the results' own"});
    d.write(std::string(name) + ".yaml", Dir::kScene);
    expect_refused("validate " + d.write("stem.yaml", std::string("job: j\nscenes:\n  - scene: ") + name + ".yaml\n    spp: 1\n"),
                   {"stem.yaml:3:12: scenes[0].scene: ", "file name less .yaml"});
  }
  expect_refused("validate " + d.write("dash.yaml", "job: -x\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n"),
                 {"dash.yaml:1:6: job: ", "not starting with '-'"});
  const std::string run = "--results " + d.results + " run " + d.path + "/job.yaml";
  for (const char* id : {"-x", " ", " a", "a "})
    expect_refused(run + " --run-id='" + id + "'", {"<command line>: --run-id: ", "must be a plain name"});
  EXPECT_TRUE(fs::is_empty(d.results));
}

// Inputs named by a path are regular files read up to a stated size: a
// device or a FIFO is refused at once (it ended in std::bad_alloc or hung).
TEST(PathRulesCli, OnlyRegularFilesOfABoundedSizeAreRead) {
  Dir d;
  expect_refused("validate /dev/zero", {"/dev/zero: ", "is not a regular file (it is a device)"});
  const std::string fifo = d.path + "/fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused("validate " + fifo, {fifo + ": ", "is not a regular file (it is a FIFO)"});
  expect_refused("eval --material 0221 --wavelength 0.55 --geometry " + fifo, {fifo + ": --geometry: ", "FIFO"});
  expect_refused("eval --material /dev/zero --wavelength 0.55 --theta-i 10 --theta-r 10 --phi 180", {"/dev/zero: ", "device"});
  fs::create_directories(d.results + "/j/r");
  ASSERT_EQ(::mkfifo((d.results + "/j/r/run.json").c_str(), 0600), 0);
  expect_refused("merge " + d.results + "/j/r", {d.results + "/j/r/run.json: ", "FIFO"});
  std::string big = "job: big\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n";
  big += "# " + std::string(size_t{1} << 20, 'x') + "\n";
  expect_refused("validate " + d.write("big.yaml", big), {"big.yaml: ", "is read up to 1 MiB"});
  // A scene that is not a scene (a password file) is refused without a word of it.
  d.write("shadow", "root:$y$j9T$secretsalt$secrethash:19000:0:99999:7:::\n");
  const std::string job = d.write("shadow-job.yaml", "job: j\nscenes:\n  - scene: shadow\n    spp: 1\n");
  const auto r = run_nefbm("validate " + job);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(d.path + "/shadow:1:1: not a scene file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("secret"), std::string::npos) << r.err;
}

}  // namespace nefbm
