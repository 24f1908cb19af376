// submit and status through the real binary, without a cluster: the scripts a
// dry run writes (and what they do when run as Slurm would run them), the
// submission through a stand-in sbatch, a bad job refused before anything is
// queued, per-shard status of a run folder, and a killed shard resuming from
// its checkpoints. tests/slurm/slurm_test.sh runs the same against a real Slurm.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using json = nlohmann::json;
using test::run_nefbm;

namespace {

namespace fs = std::filesystem;
const std::string kRoot = NEFBM_SOURCE_DIR;

struct SubmitDir : test::SpecDir {
  SubmitDir() : test::SpecDir("submit") {}
};

// Two scenes, 32 tile groups in all: every shard of 3 has some.
std::string small_job(const SubmitDir& d, const std::string& extra_scene = "") {
  d.write("lambert.yaml",
          "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 16, height: 16}\n"
          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  return d.write("job.yaml", "job: small\nseed: 7\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\n"
                             "scenes:\n  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n    spp: 4\n    tile: 16\n"
                             "  - scene: lambert.yaml\n    spp: 4\n    tile: 4\n" + extra_scene);
}

json status_of(const std::string& run_dir) {
  const auto r = run_nefbm("status " + run_dir + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return json::parse(r.out);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Runs `command` through bash with `env` (NAME=value words) set, as slurmd starts a batch script.
int shell(const std::string& env, const std::string& command) {
  const int raw = std::system((env + " bash -c '" + command + "' >/dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST(Submit, DryRunWritesTheScriptsAndSubmitsNothing) {
  SubmitDir d;
  const std::string job = small_job(d);
  // Relative --results, from another folder: the scripts must carry absolute paths.
  const fs::path cwd = fs::current_path();
  fs::current_path(d.path);
  const auto r = run_nefbm("--results res submit job.yaml --shards 3 --run-id r1 --partition short --time 0:30:00 "
                           "--cpus-per-task 2 --mem 2G --dry-run");
  fs::current_path(cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string results = fs::canonical(d.path).string() + "/res";
  const std::string run = results + "/small/r1", slurm = run + "/slurm";
  EXPECT_TRUE(contains(r.out, "wrote " + slurm + "/shards.sbatch\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "wrote " + slurm + "/merge.sbatch\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "would run: sbatch --parsable " + slurm + "/shards.sbatch\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "would run: sbatch --parsable --dependency=afterok:<array job id> " + slurm + "/merge.sbatch\n"))
      << r.out;

  const std::string bin = fs::canonical(NEFBM_BIN).string();
  const std::string catalog = fs::canonical(kRoot + "/configs/materials").string();
  const std::string shards = test::read_bytes(slurm + "/shards.sbatch");
  EXPECT_EQ(shards.rfind("#!/bin/bash\n", 0), 0u);
  const std::vector<std::string> shard_lines{
      "#SBATCH --array=0-2\n", "#SBATCH --output=" + slurm + "/slurm-%A_%a.log\n", "#SBATCH --open-mode=append\n",
      "#SBATCH --requeue\n", "#SBATCH --chdir=" + slurm + "\n", "#SBATCH --partition=short\n",
      "#SBATCH --time=0:30:00\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --mem=2G\n",
      "exec " + bin + " --catalog " + catalog + " --results " + results + " run " + fs::canonical(job).string() +
          " --run-id r1 --shard \"$shard/3\" --threads \"${SLURM_CPUS_PER_TASK:-0}\"\n",
      "shard=$((0 + SLURM_ARRAY_TASK_ID))\n", "exec >>" + slurm + "/\"shard-$shard.log\" 2>&1\n"};
  for (const std::string& line : shard_lines) EXPECT_TRUE(contains(shards, line)) << line << "\nnot in\n" << shards;
  const std::string merge = test::read_bytes(slurm + "/merge.sbatch");
  const std::vector<std::string> merge_lines{
      "#SBATCH --kill-on-invalid-dep=yes\n", "#SBATCH --output=" + slurm + "/merge.log\n", "#SBATCH --requeue\n",
      "exec " + bin + " --catalog " + catalog + " --results " + results + " merge " + run +
          " --threads \"${SLURM_CPUS_PER_TASK:-0}\"\n"};
  for (const std::string& line : merge_lines) EXPECT_TRUE(contains(merge, line)) << line << "\nnot in\n" << merge;
  EXPECT_FALSE(contains(merge, "--array"));
  EXPECT_EQ(shell("", "bash -n " + slurm + "/shards.sbatch && bash -n " + slurm + "/merge.sbatch"), 0);

  std::ifstream in(slurm + "/submit.json");
  const json rec = json::parse(in);
  EXPECT_EQ(rec["shards"], 3);
  EXPECT_EQ(rec["dry_run"], true);
  EXPECT_EQ(rec["array_job"], "");
  EXPECT_EQ(rec["run_dir"], run);
  EXPECT_FALSE(fs::exists(run + "/manifest.json"));
}

TEST(Submit, ScriptsRunAsSlurmWouldRunThemMatchAnUnshardedRun) {
  SubmitDir d;
  const std::string job = small_job(d);
  const std::string whole = d.path + "/whole", shards = d.path + "/shards";
  ASSERT_EQ(run_nefbm("--results " + whole + " run " + job + " --run-id w").status, 0);
  ASSERT_EQ(run_nefbm("--results " + shards + " submit " + job + " --shards 3 --run-id s --dry-run").status, 0);
  const std::string slurm = shards + "/small/s/slurm";
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=" + std::to_string(i) + " SLURM_CPUS_PER_TASK=1", "bash " + slurm + "/shards.sbatch"), 0) << i;
  ASSERT_EQ(shell("", "bash " + slurm + "/merge.sbatch"), 0);
  for (const char* scene : {"furnace", "lambert"})
    EXPECT_EQ(test::read_bytes(whole + "/small/w/" + std::string(scene) + "/image.exr"),
              test::read_bytes(shards + "/small/s/" + std::string(scene) + "/image.exr"))
        << scene;
}

TEST(Submit, SubmitsTheArrayThenTheMergeAfterIt) {
  SubmitDir d;
  const std::string job = small_job(d);
  // A stand-in sbatch: logs its arguments, answers with job ids as --parsable does.
  fs::create_directories(d.path + "/bin");
  const std::string calls = d.path + "/sbatch.calls";
  d.write("bin/sbatch", "#!/bin/sh\necho \"$@\" >>" + calls + "\n"
                        "if [ -n \"$SBATCH_FAIL\" ]; then echo 'sbatch: error: Invalid partition' >&2; exit 1; fi\n"
                        "n=$(wc -l <" + calls + ")\nif [ $n -eq 1 ]; then echo 4242; else echo '4243;cluster'; fi\n");
  fs::permissions(d.path + "/bin/sbatch", fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (d.path + "/bin:" + path).c_str(), 1);
  const auto r = run_nefbm("--results " + d.path + "/res submit " + job + " --shards 2 --run-id r");
  const std::string log = test::read_bytes(calls);
  fs::remove(calls);
  ::setenv("SBATCH_FAIL", "1", 1);
  const auto failed = run_nefbm("--results " + d.path + "/res submit " + job + " --shards 2 --run-id r2");
  ::unsetenv("SBATCH_FAIL");
  ::setenv("PATH", path.c_str(), 1);

  ASSERT_EQ(r.status, 0) << r.err;
  const std::string slurm = fs::canonical(d.path).string() + "/res/small/r/slurm";
  EXPECT_EQ(log, "--parsable " + slurm + "/shards.sbatch\n--parsable --dependency=afterok:4242 " + slurm + "/merge.sbatch\n");
  EXPECT_TRUE(contains(r.out, "array job 4242: 2 shards (0 to 1 of 2)")) << r.out;
  EXPECT_TRUE(contains(r.out, "merge job 4243: after array job 4242 succeeds")) << r.out;
  std::ifstream in(slurm + "/submit.json");
  const json rec = json::parse(in);
  EXPECT_EQ(rec["array_job"], "4242");
  EXPECT_EQ(rec["merge_job"], "4243");
  EXPECT_EQ(rec["dry_run"], false);
  const json s = status_of(d.path + "/res/small/r");
  EXPECT_EQ(s["array_job"], "4242");
  EXPECT_EQ(s["shard_count"], 2);

  EXPECT_EQ(failed.status, 1);
  EXPECT_TRUE(contains(failed.err, "Invalid partition")) << failed.err;
  // The cluster's refusal, not a fault of nefbm's.
  EXPECT_TRUE(contains(failed.err, "nefbm: sbatch --parsable ")) << failed.err;
  EXPECT_FALSE(contains(failed.err, "internal error")) << failed.err;
}

// Past the cluster's MaxArraySize (read from scontrol show config) the shards
// go as several arrays of one run, one merge after all of them; --max-running
// throttles each array (%K) and chains them; a MaxSubmitJobs limit (sacctmgr)
// the run would pass is refused before anything is queued. Stand-ins play
// scontrol, sacctmgr, squeue and sbatch; the scripts then run as Slurm would
// run them and the merged images match an unsharded run.
TEST(Submit, ShardsPastMaxArraySizeGoAsSeveralArraysAndOneMerge) {
  SubmitDir d;
  const std::string job = small_job(d);
  fs::create_directories(d.path + "/bin");
  const std::string calls = d.path + "/sbatch.calls";
  d.write("bin/scontrol", "#!/bin/sh\necho 'Configuration data as of 2026-12-23T00:00:00'\necho 'MaxArraySize            = 4'\n"
                          "echo 'MaxJobCount             = 10000'\n");
  d.write("bin/sbatch", "#!/bin/sh\necho \"$@\" >>" + calls + "\necho $((99 + $(wc -l <" + calls + ")))\n");
  d.write("bin/sacctmgr", "#!/bin/sh\ncase \"$*\" in *MaxSubmitJobs\\ *|*MaxSubmitJobs) echo \"${MAX_SUBMIT:-}\";; "
                          "*DefaultQOS*) echo normal;; *) echo;; esac\n");
  d.write("bin/squeue", "#!/bin/sh\necho 7; echo 8\n");
  for (const char* f : {"scontrol", "sbatch", "sacctmgr", "squeue"}) fs::permissions(d.path + "/bin/" + f, fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", (d.path + "/bin:" + path).c_str(), 1);
  const std::string results = d.path + "/res";
  const auto dry = run_nefbm("--results " + results + " submit " + job + " --shards 10 --run-id dry --dry-run");
  const auto r = run_nefbm("--results " + results + " submit " + job + " --shards 10 --max-running 3 --run-id r");
  ::setenv("MAX_SUBMIT", "10", 1);  // 10 shards and a merge, 2 queued: over
  const auto over = run_nefbm("--results " + results + " submit " + job + " --shards 10 --run-id o");
  const auto fits = run_nefbm("--results " + results + " submit " + job + " --shards 7 --run-id f --dry-run");
  ::unsetenv("MAX_SUBMIT");
  ::setenv("PATH", path.c_str(), 1);

  ASSERT_EQ(dry.status, 0) << dry.err;
  EXPECT_TRUE(contains(dry.out, "10 shards in 3 arrays of at most 4 (MaxArraySize, scontrol show config)")) << dry.out;
  EXPECT_TRUE(contains(dry.out, "--dependency=afterok:<array job 0 id>:<array job 1 id>:<array job 2 id> ")) << dry.out;
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string slurm = fs::canonical(d.path).string() + "/res/small/r/slurm";
  EXPECT_EQ(test::read_bytes(calls), "--parsable " + slurm + "/shards-0.sbatch\n"
                                     "--parsable --dependency=afterany:100 " + slurm + "/shards-1.sbatch\n"
                                     "--parsable --dependency=afterany:101 " + slurm + "/shards-2.sbatch\n"
                                     "--parsable --dependency=afterok:100:101:102 " + slurm + "/merge.sbatch\n");
  const std::vector<std::pair<std::string, std::string>> arrays{{"0-3%3", "0"}, {"0-3%3", "4"}, {"0-1%2", "8"}};
  for (size_t k = 0; k < arrays.size(); ++k) {
    const std::string script = test::read_bytes(slurm + "/shards-" + std::to_string(k) + ".sbatch");
    EXPECT_TRUE(contains(script, "#SBATCH --array=" + arrays[k].first + "\n")) << script;
    EXPECT_TRUE(contains(script, "shard=$((" + arrays[k].second + " + SLURM_ARRAY_TASK_ID))\n")) << script;
  }
  EXPECT_TRUE(contains(r.out, "array job 102: 2 shards (8 to 9 of 10)")) << r.out;
  EXPECT_TRUE(contains(r.out, "merge job 103: after array jobs 100, 101, 102 succeed")) << r.out;
  std::ifstream in(slurm + "/submit.json");
  const json rec = json::parse(in);
  EXPECT_EQ(rec["array_jobs"], json::array({"100", "101", "102"}));
  EXPECT_EQ(rec["array_job"], "100,101,102");
  EXPECT_EQ(rec["max_running"], 3);

  EXPECT_EQ(over.status, 2) << over.err;
  EXPECT_TRUE(contains(over.err, "--shards: 10 shards and a merge are 11 jobs; the cluster takes at most 10 of this user's "
                                 "at once (MaxSubmitJobs, sacctmgr) and 2 are queued: use at most 7 shards")) << over.err;
  EXPECT_FALSE(fs::exists(results + "/small/o/slurm/submit.json"));
  EXPECT_EQ(fits.status, 0) << fits.err;

  // Each task as Slurm would start it, then the merge: the images of an unsharded run.
  const std::string whole = d.path + "/whole";
  ASSERT_EQ(run_nefbm("--results " + whole + " run " + job + " --run-id w").status, 0);
  for (size_t k = 0; k < arrays.size(); ++k)
    for (int t = 0; t < (k == 2 ? 2 : 4); ++t)
      ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=" + std::to_string(t) + " SLURM_CPUS_PER_TASK=1",
                      "bash " + slurm + "/shards-" + std::to_string(k) + ".sbatch"), 0) << k << " " << t;
  for (int i = 0; i < 10; ++i)
    EXPECT_TRUE(contains(test::read_bytes(slurm + "/shard-" + std::to_string(i) + ".log"), "nefbm shard " + std::to_string(i) + "/10: "))
        << i;
  ASSERT_EQ(shell("", "bash " + slurm + "/merge.sbatch"), 0);
  for (const char* scene : {"furnace", "lambert"})
    EXPECT_EQ(test::read_bytes(whole + "/small/w/" + std::string(scene) + "/image.exr"),
              test::read_bytes(results + "/small/r/" + std::string(scene) + "/image.exr"))
        << scene;
}

TEST(Submit, ABadJobIsRefusedBeforeAnythingIsWritten) {
  SubmitDir d;
  small_job(d);
  const std::string bad = d.write("bad.yaml", "job: bad\nscenes:\n  - scene: lambert.yaml\n    sampels: 4\n");
  const std::string results = d.path + "/res";
  const auto r = run_nefbm("--results " + results + " submit " + bad + " --shards 3 --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "bad.yaml:4:5: scenes[0].sampels: unknown key")) << r.err;
  EXPECT_FALSE(fs::exists(results));
  EXPECT_EQ(run_nefbm("submit " + small_job(d) + " --shards 0 --dry-run").status, 2);
  EXPECT_EQ(run_nefbm("submit " + small_job(d) + " --shards 2 --run-id a/b --dry-run").status, 2);
  EXPECT_EQ(run_nefbm("submit " + small_job(d) + " --dry-run").status, 2);  // --shards is required
}

TEST(Submit, StatusShowsEachShardsTilesManifestAndTheMerge) {
  SubmitDir d;
  const std::string job = small_job(d);
  const std::string results = d.path + "/res", run = results + "/small/s";
  EXPECT_EQ(run_nefbm("status " + d.path).status, 2);  // not a run folder

  // Submitted, nothing run yet: N from the submit record.
  ASSERT_EQ(run_nefbm("--results " + results + " submit " + job + " --shards 3 --run-id s --dry-run").status, 0);
  json s = status_of(run);
  EXPECT_EQ(s["shard_count"], 3);
  EXPECT_EQ(s["shard_count_from"], "slurm/submit.json");
  int planned = 0;
  for (const json& sh : s["shards"]) {
    EXPECT_EQ(sh["tiles_done"], 0);
    EXPECT_GT(sh["tiles_planned"].get<int>(), 0);
    EXPECT_TRUE(sh["manifest"].is_null());
    planned += sh["tiles_planned"].get<int>();
  }
  int tiles = 0;
  const json plan = json::parse(run_nefbm("plan " + job + " --json").out);
  for (const json& n : plan["nodes"]) tiles += n["kind"] == "tile";
  EXPECT_EQ(planned, tiles);
  EXPECT_TRUE(s["merged"].is_null());

  // Shards 0 and 2 done, shard 1 not started.
  for (int i : {0, 2})
    ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id s --shard " + std::to_string(i) + "/3").status, 0);
  s = status_of(run);
  for (int i : {0, 2}) {
    const json& sh = s["shards"][i];
    EXPECT_EQ(sh["tiles_done"], sh["tiles_planned"]) << i;
    EXPECT_EQ(sh["manifest"]["file"], "manifest.shard-" + std::to_string(i) + "-of-3.json");
    EXPECT_EQ(sh["manifest"]["ok"], true);
    EXPECT_EQ(sh["manifest"]["failed"], 0);
    EXPECT_GT(sh["manifest"]["done"].get<int>(), 0);
  }
  EXPECT_EQ(s["shards"][1]["tiles_done"], 0);
  EXPECT_TRUE(s["shards"][1]["manifest"].is_null());
  const auto text = run_nefbm("status " + run);
  EXPECT_TRUE(contains(text.out, "shard 1/3: 0/")) << text.out;
  EXPECT_TRUE(contains(text.out, "no manifest yet")) << text.out;
  EXPECT_TRUE(contains(text.out, "merged: no")) << text.out;

  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id s --shard 1/3").status, 0);
  ASSERT_EQ(run_nefbm("merge " + run).status, 0);
  s = status_of(run);
  for (const json& sh : s["shards"]) EXPECT_EQ(sh["tiles_done"], sh["tiles_planned"]);
  EXPECT_EQ(s["merged"]["ok"], true);

  // Without a submit record, N comes from the shard manifests; a failed shard
  // says what failed (here its tiles' cache folder cannot be made: a file
  // stands in its place).
  const std::string blocked = d.path + "/blocked";
  std::filesystem::create_directories(blocked + "/cache");
  std::ofstream(blocked + "/cache/tile") << "not a folder";
  ASSERT_EQ(run_nefbm("--results " + blocked + " run " + job + " --run-id f --shard 0/2").status, 1);
  s = status_of(blocked + "/small/f");
  EXPECT_EQ(s["shard_count"], 2);
  EXPECT_EQ(s["shard_count_from"], "shard manifests");
  EXPECT_EQ(s["shards"][0]["manifest"]["ok"], false);
  EXPECT_GE(s["shards"][0]["manifest"]["failed"].get<int>(), 1);
  EXPECT_TRUE(contains(s["shards"][0]["manifest"]["failed_artifacts"][0].get<std::string>(),
                       ": cannot create the folder of " + blocked + "/cache/tile/"))
      << s["shards"][0]["manifest"];
  EXPECT_TRUE(contains(run_nefbm("status " + blocked + "/small/f").out, "failed tile ")) << run_nefbm("status " + blocked + "/small/f").out;
}

// A large array: status deals the tiles out as each shard's own plan does,
// without planning each shard, and its text summarises rather than listing
// a thousand idle shards.
TEST(Submit, StatusOfAThousandShardsAgreesWithEachShardsPlan) {
  SubmitDir d;
  const std::string job = small_job(d);
  const std::string results = d.path + "/res", run = results + "/small/k";
  ASSERT_EQ(run_nefbm("--results " + results + " submit " + job + " --shards 1000 --run-id k --dry-run").status, 0);
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id k --shard 5/1000").status, 0);
  const json s = status_of(run);
  ASSERT_EQ(s["shards"].size(), 1000u);
  for (int i : {0, 1, 5, 31, 32, 999}) {
    int tiles = 0;
    const json plan = json::parse(run_nefbm("plan " + job + " --json --shard " + std::to_string(i) + "/1000").out);
    for (const json& n : plan["nodes"]) tiles += n["kind"] == "tile";
    EXPECT_EQ(s["shards"][i]["tiles_planned"], tiles) << i;
  }
  EXPECT_EQ(s["shards"][5]["tiles_done"], s["shards"][5]["tiles_planned"]);
  EXPECT_EQ(s["shards_ok"], 1);
  EXPECT_EQ(s["shards_not_started"], 999);
  EXPECT_EQ(s["tiles_done"], s["shards"][5]["tiles_done"]);
  const auto text = run_nefbm("status " + run);
  EXPECT_TRUE(contains(text.out, "shards: 1 ok, 0 failed, 0 partly done, 999 not started")) << text.out;
  EXPECT_FALSE(contains(text.out, "shard 7/1000")) << text.out;
}

// run.json, slurm/submit.json and the manifests are read back: a damaged or
// edited one is bad input naming the file, its line and the field (a shard
// count of 99999999999 made status plan for ever; a wrong type was an
// internal error).
TEST(Submit, DamagedRunFilesAreBadInputNamingFileLineAndField) {
  SubmitDir d;
  const std::string job = small_job(d);
  const std::string results = d.path + "/res", run = results + "/small/b";
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id b --shard 0/2").status, 0);
  ASSERT_EQ(run_nefbm("--results " + results + " submit " + job + " --shards 2 --run-id b --dry-run").status, 0);
  const std::string submit = run + "/slurm/submit.json", info = run + "/run.json", manifest = run + "/manifest.shard-0-of-2.json";
  const std::string submit_text = test::read_bytes(submit), info_text = test::read_bytes(info),
                    manifest_text = test::read_bytes(manifest);
  const auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  struct Case {
    std::string file, text, command, says;
  };
  const std::vector<Case> cases{
      {submit, replaced(submit_text, "\"shards\": 2", "\"shards\": 99999999999"), "status",
       "submit.json:8: shards: must lie in [1, 65536], got 99999999999"},
      {submit, replaced(submit_text, "\"shards\": 2", "\"shards\": \"2\""), "status", "submit.json:8: shards: expected an integer"},
      {submit, replaced(submit_text, "\"shards\": 2", "\"shards\": 2.5"), "status", "submit.json:8: shards: expected an integer"},
      {submit, replaced(submit_text, "\"array_job\": \"\"", "\"array_job\": 17"), "status", "array_job: expected a string"},
      {submit, "[1, 2]", "status", "submit.json: submit.json: not a JSON object"},
      {info, replaced(info_text, "\"job_file\": \"", "\"job_file\": 5, \"x\": \""), "status", "run.json:2: job_file: expected a string"},
      {info, replaced(info_text, "\"job_file\": \"", "\"job_file\": 5, \"x\": \""), "merge", "run.json:2: job_file: expected a string"},
      {info, replaced(info_text, "\"catalog\": \"", "\"catalog\": [], \"x\": \""), "merge", "run.json:3: catalog: expected a string"},
      {manifest, replaced(manifest_text, "\"ok\": true", "\"ok\": \"yes\""), "status", "manifest.shard-0-of-2.json:7: ok: expected true or false"},
      {manifest, replaced(manifest_text, "\"status\": \"", "\"status\": 5, \"x\": \""), "status", ": artifacts[0].status: expected a string"},
  };
  for (const Case& c : cases) {
    const std::string original = test::read_bytes(c.file);
    test::write_bytes(c.file, c.text);
    const auto r = run_nefbm(c.command + " " + run);
    test::write_bytes(c.file, original);
    EXPECT_EQ(r.status, 2) << c.says << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, c.says)) << c.says << "\n" << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  }
  // A shard manifest's N past the bound, with no submit record to say N.
  fs::remove(submit);
  test::write_bytes(run + "/manifest.shard-0-of-99999999999.json", manifest_text);
  const auto r = run_nefbm("status " + run);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "manifest.shard-0-of-99999999999.json: shard count: N must lie in [1, 65536]")) << r.err;
}

TEST(Submit, AKilledShardResumesFromItsCheckpoints) {
  SubmitDir d;
  const std::string job = d.write("big.yaml", "job: big\nseed: 3\nscenes:\n  - scene: " + kRoot +
                                                  "/configs/scenes/furnace.yaml\n    spp: 192\n    tile: 4\n");
  const std::string ref = d.path + "/ref", cut = d.path + "/cut", run = cut + "/big/r";
  ASSERT_EQ(run_nefbm("--results " + ref + " run " + job + " --run-id r --threads 2").status, 0);
  ASSERT_EQ(run_nefbm("--results " + cut + " run " + job + " --run-id r --shard 0/2 --threads 2").status, 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(NEFBM_BIN, NEFBM_BIN, "--results", cut.c_str(), "run", job.c_str(), "--run-id", "r", "--shard", "1/2",
            "--threads", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill shard 1 once it has finished 3 tile groups (checkpoints beyond shard 0's).
  const std::string tiles = cut + "/cache/tile";
  const auto checkpoints = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(tiles)) n += e.path().extension() == ".tile";
    return n;
  };
  const int shard0 = checkpoints();
  for (int i = 0; i < 1000 && checkpoints() < shard0 + 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "shard 1 finished before the kill: make the job longer";
  const json s = status_of(run);
  const int done = s["shards"][1]["tiles_done"].get<int>();
  EXPECT_GE(done, 3);
  EXPECT_LT(done, s["shards"][1]["tiles_planned"].get<int>());
  EXPECT_TRUE(s["shards"][1]["manifest"].is_null());  // it never finished

  ASSERT_EQ(run_nefbm("--results " + cut + " run " + job + " --run-id r --shard 1/2 --threads 2").status, 0);
  std::ifstream in(run + "/manifest.shard-1-of-2.json");
  int cached = 0;
  const json m = json::parse(in);
  for (const json& a : m["artifacts"]) cached += a["kind"] == "tile" && a["status"] == "cached";
  EXPECT_EQ(cached, done);
  ASSERT_EQ(run_nefbm("merge " + run).status, 0);
  EXPECT_EQ(test::read_bytes(ref + "/big/r/furnace/image.exr"), test::read_bytes(run + "/furnace/image.exr"));
}

}  // namespace nefbm

namespace nefbm {

// Shards of one run, or runs of jobs that share work, write the same cache
// entries at once: two runs that both compute one report must not take each
// other's temporaries for report files (they did, 4 times in 30, before
// copy_cached_report skipped them).
TEST(Submit, TwoRunsWritingOneReportAtOnceBothSucceed) {
  SubmitDir d;
  const std::string job = d.write("report.yaml", "job: rep\nmaterials:\n  - id: \"0221\"\n    resolution: 8x8x16\n"
                                                 "scenes: []\nreports: [energy]\n");
  const std::string bin = NEFBM_BIN, results = d.path + "/res";
  for (int i = 0; i < 8; ++i) {
    fs::remove_all(results);
    const std::string run = bin + " --results " + results + " run " + job + " --run-id ";
    ASSERT_EQ(shell("", run + "a & pa=$!; " + run + "b & pb=$!; wait $pa && wait $pb"), 0) << "iteration " << i;
    for (const auto& e : fs::recursive_directory_iterator(results + "/rep"))
      EXPECT_FALSE(contains(e.path().string(), ".tmp.")) << e.path();
  }
}

}  // namespace nefbm
