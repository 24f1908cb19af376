// Faults an unattended night run meets on a shared machine, through the real
// binary: kill -9 at random moments, a full results folder (ENOSPC), a file
// size limit (EFBIG), a read-only results folder (EACCES, EROFS), damaged
// cache entries and checkpoints. Each may cost a clear message, never finished
// work or a wrong picture: no file under a final name is ever partial, and a
// rerun gives outputs bit-identical to those of an undisturbed run.
//
// The kill moments are random; the test prints its seed, and
// NEFBM_FAULT_SEED=<seed> replays them.

#include <pwd.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/exr_file.h"
#include "image/png_file.h"
#include "io/checked_file.h"
#include "support/child_process.h"
#include "support/temp_files.h"
#include "sampling/alias_file.h"
#include "tables/table_file.h"
#include "tile_store.h"

namespace nefbm {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Seconds = std::chrono::duration<double>;

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;
constexpr Seconds kTimeout{120};  // for any one run: far above the seconds a run takes
constexpr int kThreads = 2;

// By relative path: the bytes of every file under a final name.
using Files = std::map<std::string, std::string>;

bool temporary(const fs::path& p) { return p.filename().string().find(".tmp.") != std::string::npos; }

// The key a cache file's header carries: a table's or alias file's is its
// name (hi then lo in hex), a tile group's the hash of its name (tile_store.h).
Hash128 key_of(const fs::path& p) {
  const std::string name = p.filename().string(), stem = p.stem().string();
  if (p.extension() == ".tile") return hash_bytes(name.data(), name.size());
  if (stem.size() != 32) return {};
  return {std::stoull(stem.substr(16), nullptr, 16), std::stoull(stem.substr(0, 16), nullptr, 16)};
}

// The job's history (history.json, history.csv beside the runs), which every
// run rewrites with its own row, by design, as it moves latest.
bool job_history(const fs::path& p) { return p.filename().string().rfind("history.", 0) == 0; }

// Files whose content is the run's own (times, statuses, paths): checked for
// form, never compared byte for byte.
bool run_specific(const fs::path& p) {
  const std::string name = p.filename().string();
  return name == "run.json" || name.rfind("manifest", 0) == 0 || name == "report.html" || job_history(p);
}

Files final_files(const std::string& root, bool with_run_specific) {
  Files files;
  if (!fs::exists(root)) return files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_symlink() || !e.is_regular_file() || temporary(e.path()) || job_history(e.path())) continue;
    if (!with_run_specific && run_specific(e.path())) continue;
    files[fs::relative(e.path(), root).string()] = test::read_bytes(e.path().string());
  }
  return files;
}

// What a results folder holds, for the log, and how much of it the reference lacks.
struct Census {
  int tables = 0, alias = 0, tiles = 0, images = 0, previews = 0, other = 0, temporaries = 0;
  int unmatched = 0;  // final files the reference run has not
  std::string str() const {
    std::ostringstream s;
    s << tables << " tables, " << alias << " alias maps, " << tiles << " tile groups, " << images << " images, "
      << previews << " previews, " << other << " other files, " << temporaries << " temporaries";
    return s.str();
  }
};

// Every file under a final name in `root` must be whole: a cache entry passes
// its checksum, an image decodes, JSON parses; and, unless run-specific, it
// equals the reference's file of the same relative path where there is one.
Census inspect(const std::string& root, const Files& reference) {
  Census c;
  if (!fs::exists(root)) return c;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const fs::path& p = e.path();
    if (e.is_symlink()) {
      EXPECT_EQ(p.filename(), "latest") << p;
      EXPECT_TRUE(fs::is_directory(p)) << p << " points at no run folder";
      continue;
    }
    if (e.is_directory()) continue;
    if (temporary(p)) {
      ++c.temporaries;
      continue;
    }
    const std::string rel = fs::relative(p, root).string(), ext = p.extension().string();
    const std::string bytes = test::read_bytes(p.string());
    if (ext == ".table") {
      ++c.tables;
      EXPECT_TRUE(read_checked_file(p.string(), "TABLE", kTableFormatVersion, key_of(p)).payload) << rel;
    } else if (ext == ".alias") {
      ++c.alias;
      EXPECT_TRUE(read_checked_file(p.string(), "ALIAS", kAliasFormatVersion, key_of(p)).payload) << rel;
    } else if (ext == ".tile") {
      ++c.tiles;
      EXPECT_TRUE(read_checked_file(p.string(), "TILE", kTileFormatVersion, key_of(p)).payload) << rel;
    } else if (ext == ".exr") {
      ++c.images;
      EXPECT_NO_THROW(read_exr_rgb(p.string())) << rel;
    } else if (ext == ".png") {
      ++c.previews;
      EXPECT_NO_THROW(read_png(p.string(), false)) << rel;
    } else {
      ++c.other;
      if (ext == ".json") {
        EXPECT_TRUE(json::accept(bytes)) << rel;
      }
      if (ext == ".html") {
        EXPECT_TRUE(bytes.ends_with("</html>\n")) << rel;
      }
    }
    if (run_specific(p)) continue;
    const auto r = reference.find(rel);
    if (r == reference.end()) {
      ++c.unmatched;
      continue;
    }
    EXPECT_TRUE(bytes == r->second) << rel << " differs from the undisturbed run's (" << bytes.size() << " bytes, "
                                    << r->second.size() << " expected)";
  }
  return c;
}

// `got` holds every file of `want`, byte for byte; with `exactly`, nothing else.
void expect_files(const Files& got, const Files& want, bool exactly, const std::string& what) {
  int missing = 0, differing = 0, extra = 0;
  for (const auto& [rel, bytes] : want) {
    const auto g = got.find(rel);
    if (g == got.end()) {
      if (++missing <= 5) ADD_FAILURE() << what << ": " << rel << " is missing";
    } else if (g->second != bytes) {
      if (++differing <= 5) ADD_FAILURE() << what << ": " << rel << " differs";
    }
  }
  if (exactly)
    for (const auto& [rel, bytes] : got)
      if (!want.count(rel) && ++extra <= 5) ADD_FAILURE() << what << ": " << rel << " is extra";
  EXPECT_EQ(missing + differing + extra, 0) << what << ": " << missing << " missing, " << differing << " differing, "
                                           << extra << " extra";
}

json manifest(const std::string& run_dir) {
  std::ifstream in(run_dir + "/manifest.json");
  return json::parse(in, nullptr, false);
}

// A mount made for the test, undone when it ends.
struct Mount {
  std::string target, error;
  bool ok = false;
  Mount(const std::string& source, const std::string& target_, const char* type, unsigned long flags,
        const std::string& options = "")
      : target(target_) {
    ok = ::mount(source.c_str(), target.c_str(), type, flags, options.empty() ? nullptr : options.c_str()) == 0;
    if (!ok) error = std::strerror(errno);
  }
  ~Mount() {
    if (ok) ::umount2(target.c_str(), MNT_DETACH);
  }
  Mount(const Mount&) = delete;
  Mount& operator=(const Mount&) = delete;
};

// Bytes a file takes on a tmpfs: whole pages.
uintmax_t pages(uintmax_t bytes) { return (bytes + 4095) / 4096 * 4096; }

uintmax_t used_bytes(const std::string& mount_point) {
  struct statvfs s {};
  EXPECT_EQ(::statvfs(mount_point.c_str(), &s), 0);
  return static_cast<uintmax_t>(s.f_blocks - s.f_bfree) * s.f_frsize;
}

uint64_t fault_seed() {
  if (const char* s = std::getenv("NEFBM_FAULT_SEED"); s && *s) return std::stoull(s);
  return std::random_device{}() ^ static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

void flip_byte(const std::string& path, size_t at) {
  std::string b = test::read_bytes(path);
  ASSERT_LT(at, b.size()) << path;
  b[at] = static_cast<char>(b[at] ^ 0x02);
  test::write_bytes(path, b);
}

void truncate_to(const std::string& path, size_t size) { fs::resize_file(path, size); }

std::string first_line_with(const std::string& text, const std::string& what) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.find(what) != std::string::npos) return line;
  return "";
}

}  // namespace

// One job writing many kinds of artifact: 6 tables and alias maps of two
// materials, 208 tile groups over four renders (one of them with a time
// budget, so a budget file; the budget is so small that it always comes out
// at 1 spp, which keeps reruns bit-identical), their images and previews, and
// the energy report. About a second on 2 idle cores; its undisturbed run is the reference.
class Faults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>("fault");
    const std::string scenes = kRoot + "/configs/scenes/";
    write("lambert.yaml",
          "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 32, height: 32}\n"
          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
    job_ = write("job.yaml", "job: faults\nseed: 5\nmaterials:\n"
                             "  - id: \"0221\"\n    resolution: 24x24x48\n"
                             "  - id: \"0901\"\n    resolution: {R: 24x24x48, G: 24x24x48, B: 32x32x64}\n"
                             "scenes:\n"
                             "  - scene: " + scenes + "furnace.yaml\n    spp: 64\n    tile: 8\n"
                             "  - scene: " + scenes + "standard-object.yaml\n    for_each_material: [\"0221\", \"0901\"]\n"
                             "    spp: 16\n    max_depth: 3\n    tile: 16\n"
                             "  - scene: lambert.yaml\n    time_budget_s: 0.000001\n    tile: 8\n"
                             "reports: [energy]\n");
    // What a previous night left: a smaller job sharing the 0221 tables.
    earlier_job_ = write("earlier.yaml", "job: faults\nseed: 5\nmaterials:\n  - id: \"0221\"\n    resolution: 24x24x48\n"
                                         "scenes:\n  - scene: lambert.yaml\n    spp: 8\n    tile: 8\n"
                                         "reports: [energy]\n");
  }
  static void TearDownTestSuite() {
    ref_.reset();
    dir_.reset();
  }

  struct Reference {
    std::string root, error;
    double seconds = 0.0;
    Files files;  // its final files, run-specific ones aside
  };
  // The undisturbed run, made on first use (ctest runs each test in a process of its own).
  static const Reference& reference() {
    if (!ref_) {
      ref_ = std::make_unique<Reference>();
      ref_->root = path("reference");
      const auto t0 = std::chrono::steady_clock::now();
      const test::ChildRun r = test::run_child(args(ref_->root), kTimeout);
      ref_->seconds = Seconds(std::chrono::steady_clock::now() - t0).count();
      if (r.status != 0) ref_->error = "the undisturbed run failed (" + std::to_string(r.status) + "): " + r.err;
      ref_->files = final_files(ref_->root, false);
      std::cout << "[ fault    ] undisturbed run: " << ref_->seconds << " s, " << ref_->files.size() << " files\n";
    }
    return *ref_;
  }

  static std::string write(const std::string& name, const std::string& text) {
    const std::string p = dir_->path + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  static std::vector<std::string> args(const std::string& root, const std::string& run_id = "r",
                                       const std::string& job = job_) {
    return {"--results", root, "run", job, "--run-id", run_id, "--threads", std::to_string(kThreads)};
  }
  static std::string path(const std::string& name) { return dir_->path + "/" + name; }

  // The run ended by itself, with exit status 1 and a message naming a file
  // under `root` and the system's reason, and no internal error.
  static void expect_write_failure(const test::ChildRun& r, const std::string& root, const std::string& reason) {
    EXPECT_FALSE(r.timed_out) << "the run hung";
    EXPECT_EQ(r.signal, 0) << "the run crashed: " << r.err;
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    bool named = false;
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);)
      named = named || (line.find("cannot ") != std::string::npos && line.find(" " + root + "/") != std::string::npos &&
                        line.find(": " + reason) != std::string::npos);
    EXPECT_TRUE(named) << "no message names a file under " << root << " and '" << reason << "':\n" << r.err;
    // Nothing failed but writes, so no knock-on error hides the reason; and no
    // work started after the first: only what ran beside it failed too. (The
    // progress lines name every failed artifact.)
    int failed = 0;
    std::istringstream progress(r.err);
    for (std::string line; std::getline(progress, line);) {
      if (line.find(": failed (") == std::string::npos) continue;
      ++failed;
      EXPECT_NE(line.find(reason), std::string::npos) << line;
    }
    EXPECT_LE(failed, kThreads) << "the run went on after its first write failure:\n" << r.err;
  }

  static inline std::unique_ptr<test::TempDir> dir_;
  static inline std::string job_, earlier_job_;
  static inline std::unique_ptr<Reference> ref_;
};

TEST_F(Faults, KillNineAnywhereThenRerunGivesTheSameOutputs) {
  const Reference& ref = reference();
  ASSERT_EQ(ref.error, "");
  const uint64_t seed = fault_seed();
  std::cout << "[ fault    ] NEFBM_FAULT_SEED=" << seed << " replays these kills\n";
  RecordProperty("NEFBM_FAULT_SEED", std::to_string(seed));
  SCOPED_TRACE("NEFBM_FAULT_SEED=" + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> moment(0.0, ref.seconds);
  const std::string root = path("killed");
  constexpr int kKills = 12, kPerRound = 6, kMaxRounds = 12;
  int kills = 0, rounds = 0, finished_first = 0;
  // A round: a fresh run killed at random moments, each rerun resuming the
  // last; the moments are times into one undisturbed run, so the kills spread
  // over start, tables, tiles, images and the report.
  while (kills < kKills && rounds < kMaxRounds) {
    ++rounds;
    fs::remove_all(root);
    std::vector<double> at(kPerRound);
    for (double& t : at) t = moment(rng);
    std::sort(at.begin(), at.end());
    double previous = 0.0;
    for (double t : at) {
      test::Child child(args(root));
      child.wait_for(Seconds(t - previous));
      previous = t;
      child.kill();
      if (!child.killed()) {  // it finished first
        ASSERT_EQ(child.exit_status(), 0) << child.err();
        ++finished_first;
        break;
      }
      ++kills;
      const Census c = inspect(root, ref.files);
      EXPECT_EQ(c.unmatched, 0) << "final files the undisturbed run has not";
      std::cout << "[ fault    ] kill " << kills << " (round " << rounds << ") at " << t << " s: " << c.str() << "\n";
    }
    const test::ChildRun done = test::run_child(args(root), kTimeout);
    ASSERT_EQ(done.status, 0) << done.err;
    expect_files(final_files(root, false), ref.files, true, "round " + std::to_string(rounds));
    EXPECT_EQ(inspect(root, ref.files).temporaries, 0) << "the killed runs' temporaries were not swept";
    EXPECT_EQ(fs::read_symlink(root + "/faults/latest"), "r");
  }
  std::cout << "[ fault    ] " << kills << " kills in " << rounds << " rounds, all survived; " << finished_first
            << " runs finished before their kill\n";
  EXPECT_GE(kills, 10);
}

TEST_F(Faults, AFullResultsFolderStopsTheRunWithItsReasonAndDamagesNothing) {
  const Reference& ref = reference();
  ASSERT_EQ(ref.error, "");
  const std::string root = path("full");
  fs::create_directories(root);
  Mount tmpfs("tmpfs", root, "tmpfs", 0, "size=64m");
  if (!tmpfs.ok)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << tmpfs.error
                 << "): a full folder is not tested; the file size limit test covers write failures";
  ASSERT_EQ(test::run_child(args(root, "earlier", earlier_job_), kTimeout).status, 0);
  const Files before = final_files(root, true);
  const uintmax_t earlier_used = used_bytes(root);
  uintmax_t need = 0;  // what tonight's run adds
  for (const auto& [rel, bytes] : ref.files)
    if (!before.count(rel)) need += pages(bytes.size());
  // Room for none, a third and nine tenths of it: the run stops at its first
  // write, midway and near its end; each attempt resumes the last.
  for (const double share : {0.0, 0.33, 0.9}) {
    SCOPED_TRACE("room for " + std::to_string(share) + " of the run");
    const auto size = earlier_used + static_cast<uintmax_t>(share * static_cast<double>(need));
    ASSERT_EQ(::mount("tmpfs", root.c_str(), "tmpfs", MS_REMOUNT, ("size=" + std::to_string(size)).c_str()), 0)
        << std::strerror(errno);
    const test::ChildRun r = test::run_child(args(root), kTimeout);
    expect_write_failure(r, root, std::strerror(ENOSPC));
    inspect(root, ref.files);
    expect_files(final_files(root, true), before, false, "the earlier run");
    EXPECT_EQ(fs::read_symlink(root + "/faults/latest"), "earlier") << "a failed run moved latest";
    std::cout << "[ fault    ] disk full, room for " << share << " of the run: exit " << r.status << ", "
              << first_line_with(r.err, std::strerror(ENOSPC)) << "\n";
  }
  ASSERT_EQ(::mount("tmpfs", root.c_str(), "tmpfs", MS_REMOUNT, "size=64m"), 0) << std::strerror(errno);
  const test::ChildRun rerun = test::run_child(args(root), kTimeout);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  expect_files(final_files(root, false), ref.files, false, "the rerun with room");
  expect_files(final_files(root, true), before, false, "the earlier run");
}

// A full disk can also refuse a folder: its inodes used up (ENOSPC too). With
// room for the run folder and run.json only, the first thing the report-only
// job creates is its report's cache folder: a write failure like any other,
// which stops the run and names the folder, no internal error; latest stays.
TEST_F(Faults, NoRoomForTheReportsFolderStopsTheRun) {
  const std::string root = path("no-inodes");
  fs::create_directories(root);
  Mount tmpfs("tmpfs", root, "tmpfs", 0, "size=64m");
  if (!tmpfs.ok) GTEST_SKIP() << "cannot mount a tmpfs here (" << tmpfs.error << ")";
  ASSERT_EQ(test::run_child(args(root, "earlier", earlier_job_), kTimeout).status, 0);  // the 0221 tables
  const std::string job = write("report-only.yaml", "job: faults\nseed: 5\nmaterials:\n  - id: \"0221\"\n"
                                                    "    resolution: 24x24x48\nscenes: []\nreports: [energy]\n");
  const Files before = final_files(root, true);
  struct statvfs s {};
  ASSERT_EQ(::statvfs(root.c_str(), &s), 0);
  const std::string inodes = "nr_inodes=" + std::to_string(s.f_files - s.f_ffree + 2);
  ASSERT_EQ(::mount("tmpfs", root.c_str(), "tmpfs", MS_REMOUNT, inodes.c_str()), 0) << std::strerror(errno);
  const test::ChildRun r = test::run_child(args(root, "r", job), kTimeout);
  expect_write_failure(r, root, std::strerror(ENOSPC));
  const std::string failed = first_line_with(r.err, "report energy: failed");
  EXPECT_NE(failed.find("cannot create the folder of " + root + "/cache/report/"), std::string::npos) << r.err;
  expect_files(final_files(root, true), before, false, "the earlier run");
  EXPECT_EQ(fs::read_symlink(root + "/faults/latest"), "earlier");
  ASSERT_EQ(::mount("tmpfs", root.c_str(), "tmpfs", MS_REMOUNT, "nr_inodes=100000"), 0) << std::strerror(errno);
  const test::ChildRun rerun = test::run_child(args(root, "r", job), kTimeout);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_TRUE(fs::exists(root + "/faults/r/reports/energy/energy.json"));
  EXPECT_EQ(fs::read_symlink(root + "/faults/latest"), "r");
}

TEST_F(Faults, AFileSizeLimitStopsTheRunWithItsReasonAndDamagesNothing) {
  const Reference& ref = reference();
  ASSERT_EQ(ref.error, "");
  const std::string root = path("limited");
  ASSERT_EQ(test::run_child(args(root, "earlier", earlier_job_), kTimeout).status, 0);
  const Files before = final_files(root, true);
  size_t largest = 0;  // of what tonight's run adds
  for (const auto& [rel, bytes] : ref.files)
    if (!before.count(rel)) largest = std::max(largest, bytes.size());
  // 16 KiB stops the first tables; one byte below the largest file lets all else through.
  for (const size_t limit : {size_t{16384}, largest - 1}) {
    SCOPED_TRACE("RLIMIT_FSIZE " + std::to_string(limit));
    test::ChildSetup setup;
    setup.max_file_size = limit;
    const test::ChildRun r = test::run_child(args(root), kTimeout, setup);
    expect_write_failure(r, root, std::strerror(EFBIG));
    inspect(root, ref.files);
    expect_files(final_files(root, true), before, false, "the earlier run");
    std::cout << "[ fault    ] file size limit " << limit << ": exit " << r.status << ", "
              << first_line_with(r.err, std::strerror(EFBIG)) << "\n";
  }
  const test::ChildRun rerun = test::run_child(args(root), kTimeout);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  expect_files(final_files(root, false), ref.files, false, "the rerun without a limit");
  expect_files(final_files(root, true), before, false, "the earlier run");
}

// A run into an existing run folder and one into a new folder, both refused
// at their first write; the earlier run stays as it was.
TEST_F(Faults, AResultsFolderNotWritableByItsUserStopsTheRun) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root, to run nefbm as nobody (root ignores permission bits)";
  const passwd* nobody = ::getpwnam("nobody");
  if (!nobody) GTEST_SKIP() << "no user 'nobody' to run nefbm as";
  const std::string root = path("not-mine");
  ASSERT_EQ(test::run_child(args(root, "earlier", earlier_job_), kTimeout).status, 0);
  const Files before = final_files(root, true);
  test::ChildSetup setup;
  setup.uid = nobody->pw_uid;
  setup.gid = nobody->pw_gid;
  for (const auto& a : {args(root, "earlier", earlier_job_), args(root)}) {
    const test::ChildRun r = test::run_child(a, kTimeout, setup);
    expect_write_failure(r, root, std::strerror(EACCES));
    std::cout << "[ fault    ] not writable: exit " << r.status << ", " << r.err;
  }
  inspect(root, {});
  expect_files(final_files(root, true), before, true, "the earlier run");
}

TEST_F(Faults, AReadOnlyResultsFolderStopsTheRun) {
  const std::string root = path("ro-source"), view = path("ro");
  ASSERT_EQ(test::run_child(args(root, "earlier", earlier_job_), kTimeout).status, 0);
  const Files before = final_files(root, true);
  fs::create_directories(view);
  Mount bind(root, view, nullptr, MS_BIND);
  if (!bind.ok) GTEST_SKIP() << "cannot bind-mount a folder here (" << bind.error << ")";
  ASSERT_EQ(::mount(nullptr, view.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr), 0)
      << std::strerror(errno);
  for (const auto& a : {args(view, "earlier", earlier_job_), args(view)}) {
    const test::ChildRun r = test::run_child(a, kTimeout);
    expect_write_failure(r, view, std::strerror(EROFS));
    std::cout << "[ fault    ] read-only: exit " << r.status << ", " << r.err;
  }
  inspect(root, {});
  expect_files(final_files(root, true), before, true, "the earlier run");
}

// Damage of every kind to tile checkpoints, tables, alias maps, the report's
// cache entry and the budget file: each detected, rebuilt, and the outputs
// (and the cache) bit-identical to the reference again.
TEST_F(Faults, DamagedCacheEntriesAndCheckpointsAreRebuilt) {
  const Reference& ref = reference();
  ASSERT_EQ(ref.error, "");
  const std::string root = path("damaged");
  fs::copy(ref.root, root, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  // The reference's artifacts by label, with their files relative to the results folder.
  std::map<std::string, std::string> file_of;
  std::string report_dir;
  const json ref_manifest = manifest(ref.root + "/faults/r");
  for (const json& a : ref_manifest["artifacts"]) {
    const std::string kind = a["kind"];
    if (kind != "tile" && kind != "table" && kind != "alias") continue;
    for (const json& o : a["outputs"])
      if (fs::path(o.get<std::string>()).extension() == "." + kind)
        file_of[a["label"]] = root + "/" + fs::relative(o.get<std::string>(), ref.root).string();
  }
  for (const auto& e : fs::directory_iterator(root + "/cache/report")) report_dir = e.path().string();
  ASSERT_EQ(file_of.size(), 208u + 12u);
  ASSERT_FALSE(report_dir.empty());
  const std::string budget = root + "/faults/r/budget/lambert.spp";
  struct Round {
    std::vector<std::string> rebuilt;  // labels of the artifacts damaged
    std::vector<std::function<void()>> damage;
    bool budget_damaged;
  };
  auto size_of = [](const std::string& p) { return static_cast<size_t>(fs::file_size(p)); };
  auto at = [&](const std::string& label) { return file_of.at(label); };
  const std::vector<Round> rounds{
      {{"tile furnace #0", "tile furnace #1", "tile standard-object-0221 #0", "tile standard-object-0221 #1",
        "tile standard-object-0901 #0", "tile lambert #0", "table 0901 B 32x32x64", "alias 0221 G 24x24x48",
        "report energy"},
       {[&] { flip_byte(at("tile furnace #0"), 64 + (size_of(at("tile furnace #0")) - 64) / 2); },  // payload
        [&] { truncate_to(at("tile furnace #1"), size_of(at("tile furnace #1")) / 2); },
        [&] { flip_byte(at("tile standard-object-0221 #0"), 56); },  // the header's checksum
        [&] { truncate_to(at("tile standard-object-0221 #1"), 0); },
        [&] { test::write_bytes(at("tile standard-object-0901 #0"), test::read_bytes(at("tile standard-object-0901 #0")) + "x"); },
        // Another group's checkpoint: a valid checksum, made for another key.
        [&] { fs::copy_file(at("tile lambert #1"), at("tile lambert #0"), fs::copy_options::overwrite_existing); },
        [&] { truncate_to(at("table 0901 B 32x32x64"), size_of(at("table 0901 B 32x32x64")) / 2); },
        [&] { flip_byte(at("alias 0221 G 24x24x48"), size_of(at("alias 0221 G 24x24x48")) / 2); },
        [&] { flip_byte(report_dir + "/energy.json", size_of(report_dir + "/energy.json") / 2); },
        [&] { flip_byte(budget, 0); }},
       true},
      {{"tile standard-object-0901 #1", "table 0221 R 24x24x48", "alias 0901 R 24x24x48", "report energy"},
       {[&] { flip_byte(at("tile standard-object-0901 #1"), 100); },
        [&] { flip_byte(at("table 0221 R 24x24x48"), 76); },
        [&] { truncate_to(at("alias 0901 R 24x24x48"), 63); },
        [&] { truncate_to(report_dir + "/energy.csv", size_of(report_dir + "/energy.csv") - 1); },
        [&] { truncate_to(budget, size_of(budget) - 1); }},
       true},
      {{"report energy"}, {[&] { flip_byte(report_dir + "/complete", 76); }}, false},
  };
  for (size_t i = 0; i < rounds.size(); ++i) {
    SCOPED_TRACE("damage round " + std::to_string(i + 1));
    for (const auto& d : rounds[i].damage) d();
    const test::ChildRun r = test::run_child(args(root), kTimeout);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("lambert.spp is damaged") != std::string::npos, rounds[i].budget_damaged) << r.err;
    expect_files(final_files(root, false), ref.files, true, "after the rerun");
    std::set<std::string> rebuilt(rounds[i].rebuilt.begin(), rounds[i].rebuilt.end());
    const json m = manifest(root + "/faults/r");
    for (const json& a : m["artifacts"]) {
      const std::string label = a["label"], kind = a["kind"], status = a["status"];
      if (kind == "tile" || kind == "table" || kind == "alias" || kind == "report") {
        EXPECT_EQ(status, rebuilt.count(label) ? "done" : "cached") << label;
      }
    }
    std::cout << "[ fault    ] damage round " << i + 1 << ": " << rounds[i].damage.size() << " entries damaged, "
              << rounds[i].rebuilt.size() << " rebuilt\n";
  }
  // A merge cannot choose again (the shards rendered with the lost choice): it refuses, naming the file.
  flip_byte(budget, 0);
  const test::ChildRun merge = test::run_child({"merge", root + "/faults/r"}, kTimeout);
  EXPECT_EQ(merge.status, 2) << merge.err;
  EXPECT_NE(merge.err.find(budget + ": budget: damaged"), std::string::npos) << merge.err;
}

}  // namespace nefbm
