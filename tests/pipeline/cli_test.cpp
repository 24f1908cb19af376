// The CLI contract of issue 2, driven through the real binary and catalog.

#include <sys/resource.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using test::run_nefbm;
using json = nlohmann::json;

TEST(Cli, HelpListsTheSubcommands) {
  const auto r = run_nefbm("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"materials", "eval", "energy"}) EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(Cli, EvalReadsGeometriesFromStdin) {
  const auto r = run_nefbm("eval --material 0221 --channel G --geometry -", "30 30 180\n-30 45 45\n\n# comment\n10 90 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::vector<json> rows;
  while (std::getline(lines, line)) rows.push_back(json::parse(line));
  ASSERT_EQ(rows.size(), 3u);
  for (const json& j : rows) {
    for (const char* k : {"brdf", "first_surface", "diffuse", "volumetric"}) ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_NEAR(j["brdf"].get<double>(),
                j["first_surface"].get<double>() + j["diffuse"].get<double>() + j["volumetric"].get<double>(), 1e-12);
  }
  EXPECT_GT(rows[0]["first_surface"].get<double>(), rows[1]["first_surface"].get<double>());  // mirror beats off-specular
  EXPECT_EQ(rows[2]["brdf"].get<double>(), 0.0);  // theta_r = 90: on the horizon
}

TEST(Cli, EvalSingleGeometryMatchesTheStdinForm) {
  const auto a = run_nefbm("eval --material 0221 --wavelength 0.55 --theta-i -30 --theta-r 45 --phi 45");
  const auto b = run_nefbm("eval --material 0221 --wavelength 0.55 --geometry -", "30 45 135\n");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(json::parse(a.out)["brdf"], json::parse(b.out)["brdf"]);
}

TEST(Cli, EnergyPrintsItsArrays) {
  const auto r = run_nefbm("energy --material 0221 --channel R --theta-i 0,10,30,60,85,89 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : {"theta_i", "albedo", "first_surface", "diffuse", "volumetric"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j[k].size(), 6u) << k;
  }
  EXPECT_EQ(j["theta_i"][3].get<double>(), 60.0);
  for (size_t i = 0; i < 6; ++i)
    EXPECT_NEAR(j["albedo"][i].get<double>(), j["first_surface"][i].get<double>() +
                                                   j["diffuse"][i].get<double>() + j["volumetric"][i].get<double>(),
                1e-12);
}

TEST(Cli, BadGeometryLineIsExitTwoWithLine) {
  const auto r = run_nefbm("eval --material 0221 --channel G --geometry -", "30 30 180\n10 20 abc\n40 40 0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("<stdin>:2:7: dphi"), std::string::npos) << r.err;
  // The lines before it were answered as they were read; nothing after it.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const auto first = run_nefbm("eval --material 0221 --channel G --geometry -", "30 30 180\n");
  EXPECT_EQ(r.out, first.out);
}

// Measurement tables write a geometry as "30, 30, 180": a comma between two
// numbers reads as a space does, with spaces around it or not.
TEST(Cli, EvalGeometryNumbersMaySeparateByCommas) {
  const std::string eval = "eval --material 0221 --channel G --geometry -";
  const auto spaced = run_nefbm(eval, "30 30 180\n-30\t45 45\n");
  ASSERT_EQ(spaced.status, 0) << spaced.err;
  for (const char* input : {"30,30,180\n-30,45,45\n", "30, 30, 180\n-30 ,45 , 45  # CSV\n", "30 ,30 180\n-30,\t45 45\n"}) {
    const auto r = run_nefbm(eval, input);
    EXPECT_EQ(r.status, 0) << input << r.err;
    EXPECT_EQ(r.out, spaced.out) << input;
  }
  struct Bad {
    const char* input;
    const char* says;
  };
  for (const Bad& b : {Bad{"30,,30,180\n", "<stdin>:1:4: geometry: expected a number after the comma"},
                       Bad{"30, 30, 180,\n", "<stdin>:1:13: geometry: expected a number after the comma"},
                       Bad{",30 30 180\n", "<stdin>:1:1: theta_i: expected a number of degrees, got ''"},
                       Bad{"30 30 180, 5\n", "<stdin>:1:12: geometry: expected three numbers"}}) {
    const auto r = run_nefbm(eval, b.input);
    EXPECT_EQ(r.status, 2) << b.input;
    EXPECT_NE(r.err.find(b.says), std::string::npos) << b.input << "\nwant: " << b.says << "\ngot: " << r.err;
  }
}

// eval --geometry - answers each line as it is read: a program that sends one
// line and waits for its answer gets it before it sends the next (or closes).
TEST(Cli, EvalAnswersEachLineBeforeTheNextArrives) {
  const test::TempDir d("cli_stream");
  const std::string script = d.path + "/coprocess.sh";
  std::ofstream(script) << "coproc E { \"$1\" eval --material 0221 --channel G --geometry -; }\n"
                           "echo '30 30 180' >&\"${E[1]}\"\n"
                           "read -r -t 20 first <&\"${E[0]}\" || { echo 'no answer before the input ended'; exit 1; }\n"
                           "echo '40 40 0' >&\"${E[1]}\"\n"
                           "read -r -t 20 second <&\"${E[0]}\" || { echo 'no second answer'; exit 1; }\n"
                           "eval \"exec ${E[1]}>&-\"\n"
                           "wait\n"
                           "echo \"$first\"; echo \"$second\"\n";
  const auto r = test::run_shell("bash " + script + " " + NEFBM_BIN);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, run_nefbm("eval --material 0221 --channel G --geometry -", "30 30 180\n40 40 0\n").out);
}

// However long the input, eval's memory stays that of one line: a million
// lines (which took about 280 MB when all were read first) peak no higher
// than a thousand do, and under 100 MB. ASan's quarantine would hold every
// freed line (up to 256 MB), so it is kept small here; its other overhead is
// why the absolute bound holds only in the plain build.
TEST(Cli, EvalStreamsLongInputInBoundedMemory) {
  const auto peak_kib = [](int lines) {
    const auto r = test::run_shell("yes '30 30 180' | head -n " + std::to_string(lines) +
                                   " | ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:quarantine_size_mb=1\" " + std::string(NEFBM_BIN) +
                                   " eval --material 0221 --channel G --geometry - | wc -l");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::stol(r.out), lines);
    rusage children{};
    EXPECT_EQ(::getrusage(RUSAGE_CHILDREN, &children), 0);
    return children.ru_maxrss;  // the largest child's peak so far, in KiB
  };
  const long few = peak_kib(1000), many = peak_kib(1000000);
  EXPECT_LT(many - few, 20 * 1024) << "KiB: " << few << " for a thousand lines, " << many << " for a million";
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(many, 100 * 1024) << "KiB";
#endif
  // A line that never ends is refused at its length, not read into memory.
  const auto endless = test::run_shell("head -c 10000000 /dev/zero | tr '\\0' ' ' | " + std::string(NEFBM_BIN) +
                                         " eval --material 0221 --channel G --geometry -");
  EXPECT_EQ(endless.status, 2);
  EXPECT_NE(endless.err.find("<stdin>:1:1: geometry: line longer than 4096 bytes"), std::string::npos) << endless.err;
}

TEST(Cli, PolarAngleOutsideMinus90To90IsExitTwo) {
  // 1000 deg was read as 280 = -80 deg, and gave a BRDF.
  const auto flag = run_nefbm("eval --material 0221 --channel G --theta-i 1000 --theta-r 10 --phi 0");
  EXPECT_EQ(flag.status, 2);
  EXPECT_NE(flag.err.find("--theta-i"), std::string::npos) << flag.err;
  EXPECT_NE(flag.err.find("[-90, 90]"), std::string::npos) << flag.err;
  EXPECT_TRUE(flag.out.empty());
  EXPECT_EQ(run_nefbm("eval --material 0221 --channel G --theta-i 10 --theta-r -90.5 --phi 0").status, 2);
  const auto file = run_nefbm("eval --material 0221 --channel G --geometry -", "30 30 180\n10 95 0\n");
  EXPECT_EQ(file.status, 2);
  EXPECT_NE(file.err.find("<stdin>:2:4: theta_r"), std::string::npos) << file.err;
  // The horizon and the far side stay valid; phi is any azimuth.
  EXPECT_EQ(run_nefbm("eval --material 0221 --channel G --theta-i -90 --theta-r 90 --phi 720").status, 0);
}

TEST(Cli, BadMaterialFileIsExitTwoWithFileFieldLine) {
  const std::string path = "/tmp/nefbm_cli_bad_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "id: \"9999\"\nname: x\ncategory: soil\nreference:\n  - wavelength_um: 0.5\n    n: -1\n";
  const auto r = run_nefbm("energy --material " + path + " --channel G --json");
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path + ":6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reference[0].n"), std::string::npos) << r.err;
}

TEST(Cli, UnknownIdAndBadOptionsAreExitTwo) {
  EXPECT_EQ(run_nefbm("energy --material 4242 --channel G").status, 2);
  EXPECT_EQ(run_nefbm("energy --material 0221 --channel Q").status, 2);
  EXPECT_EQ(run_nefbm("energy --material 0221 --channel G --wavelength 0.5").status, 2);
  EXPECT_EQ(run_nefbm("energy --material 0221 --channel G --theta-i 0,95").status, 2);
  EXPECT_EQ(run_nefbm("eval --material 0221 --wavelength -1 --theta-i 0 --theta-r 0 --phi 0").status, 2);
  EXPECT_EQ(run_nefbm("frobnicate").status, 2);
  // Only what --samples and --seed shape needs a table: without --table they are refused, not ignored.
  for (const char* opt : {"--samples 100", "--seed 3"}) {
    const auto r = run_nefbm(std::string("energy --material 0221 --channel G ") + opt);
    EXPECT_EQ(r.status, 2) << opt;
    EXPECT_NE(r.err.find("requires --table"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  // A near miss names every id it resembles, not the first.
  const auto near = run_nefbm("materials show 022");
  EXPECT_EQ(near.status, 2);
  EXPECT_NE(near.err.find("; did you mean 0202, 0221, 0222 or 0223?"), std::string::npos) << near.err;
  EXPECT_EQ(run_nefbm("materials show 4242").err.find("did you mean"), std::string::npos);
}

// --results and --catalog read the same before or after the subcommand (and
// after a nested one: materials show ID).
TEST(Cli, GlobalOptionsAreReadAfterTheSubcommandToo) {
  const test::TempDir d("cli_global");
  const std::string catalog = d.path + "/catalog";
  std::filesystem::create_directories(catalog);
  std::filesystem::copy_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0221-red-dirt.yaml", catalog + "/0221-red-dirt.yaml");
  for (const std::string& args : {"--catalog " + catalog + " materials --json", "materials --json --catalog " + catalog,
                                  "materials --catalog " + catalog + " --json"}) {
    const auto r = run_nefbm(args);
    ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
    EXPECT_EQ(json::parse(r.out).size(), 1u) << args;  // only the one material copied
  }
  EXPECT_EQ(run_nefbm("materials show 0202 --catalog " + catalog).status, 2);  // not in that catalog
  EXPECT_EQ(run_nefbm("materials show 0221 --json --catalog " + catalog).status, 0);
  // run JOB --results DIR: the run lands under DIR.
  const std::string job = d.path + "/job.yaml";
  std::ofstream(d.path + "/lambert.yaml") << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                                              "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                                              "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  std::ofstream(job) << "job: small\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n";
  const auto run = run_nefbm("run " + job + " --run-id r --results " + d.path + "/results");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(d.path + "/results/small/r/lambert/image.exr"));
  // An option no one knows is still refused, wherever it stands.
  const auto unknown = run_nefbm("materials --frobnicate");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--frobnicate"), std::string::npos) << unknown.err;
}

// A word where the subcommand goes that names none is said to be unknown.
TEST(Cli, AnUnknownSubcommandIsNamed) {
  for (const char* args : {"frobnicate", "--results /tmp frobnicate --json", "frobnicate --catalog /tmp"}) {
    const auto r = run_nefbm(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("nefbm: <command line>: unknown subcommand 'frobnicate'"), std::string::npos) << args << "\n" << r.err;
  }
  const auto none = run_nefbm("--results /tmp");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("A subcommand is required"), std::string::npos) << none.err;
}

TEST(Cli, MaterialsShowPrintsParametersAndAlbedo) {
  const auto r = run_nefbm("materials show 0221 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["name"], "Red Dirt");
  for (const char* c : {"R", "G", "B"})
    for (const char* t : {"0", "60", "85"}) EXPECT_GT(j["albedo"][c][t]["albedo"].get<double>(), 0.0) << c << t;
  EXPECT_TRUE(j["extra"].contains("source"));
  const auto text = run_nefbm("materials show 0221");
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("85 deg"), std::string::npos);
}

}  // namespace nefbm

namespace nefbm {

using test::run_nefbm;
using json = nlohmann::json;

namespace {
struct TempResults : test::TempDir {
  TempResults() : test::TempDir("cli_results") {}
};
}  // namespace

TEST(Cli, TabulateBuildsThenFindsInTheCache) {
  TempResults r;
  const std::string args = "--results " + r.path + " tabulate --material 0221 --channel G --resolution 12x12x24 --json";
  const auto first = run_nefbm(args);
  ASSERT_EQ(first.status, 0) << first.err;
  const json a = json::parse(first.out);
  for (const char* k : {"build_s", "bytes", "diffuse_share", "l2_rel", "max_rel", "cached"}) ASSERT_TRUE(a.contains(k)) << k;
  EXPECT_FALSE(a["cached"].get<bool>());
  EXPECT_GT(a["bytes"].get<double>(), 12 * 12 * 24 * 8);
  EXPECT_GT(a["diffuse_share"].get<double>(), 0.0);
  EXPECT_LT(a["diffuse_share"].get<double>(), 1.0);
  const json b = json::parse(run_nefbm(args).out);
  EXPECT_TRUE(b["cached"].get<bool>());
  EXPECT_EQ(a["l2_rel"], b["l2_rel"]);
  EXPECT_EQ(run_nefbm("tabulate --material 0221 --channel G --resolution 12x12").status, 2);
  EXPECT_EQ(run_nefbm("tabulate --material 0221 --channel X").status, 2);
}

TEST(Cli, TabulateOutWritesACheckedTableFile) {
  TempResults r;
  const std::string out = r.path + "/t.table";
  const auto res = run_nefbm("--results " + r.path + " tabulate --material 0221 --channel R --resolution 8x8x16 --out " + out);
  ASSERT_EQ(res.status, 0) << res.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_GT(std::filesystem::file_size(out), 8u * 8 * 16 * 8);
}

TEST(Cli, EnergyWithTableAddsTableAndSampledAlbedo) {
  TempResults r;
  const auto res = run_nefbm("--results " + r.path +
                             " energy --material 0221 --channel G --theta-i 0,60,85 --table 20x20x40 --samples 20000 --json");
  ASSERT_EQ(res.status, 0) << res.err;
  const json j = json::parse(res.out);
  for (size_t i = 0; i < 3; ++i) {
    const double t = j["albedo_table"][i], s = j["albedo_sampled"][i], e = j["albedo_sampled_stderr"][i];
    EXPECT_GT(e, 0.0);
    EXPECT_LT(std::fabs(s - t), 5 * e) << i;
    EXPECT_LT(std::fabs(t - j["albedo"][i].get<double>()), 0.2 * j["albedo"][i].get<double>()) << i;
  }
  // Fixed seed: the same numbers twice.
  EXPECT_EQ(res.out, run_nefbm("--results " + r.path +
                               " energy --material 0221 --channel G --theta-i 0,60,85 --table 20x20x40 --samples 20000 --json")
                         .out);
}

TEST(Cli, SweepResolutionReportsEachResolution) {
  const auto res = run_nefbm("sweep-resolution --material 0221 --channel G --resolutions 8x8x16,16x16x32 --json");
  ASSERT_EQ(res.status, 0) << res.err;
  const json j = json::parse(res.out);
  ASSERT_EQ(j["resolutions"].size(), 2u);
  EXPECT_EQ(j["resolutions"][1]["resolution"], "16x16x32");
  for (const json& r : j["resolutions"]) {
    for (const char* k : {"build_s", "bytes", "l2_rel", "max_rel"}) ASSERT_TRUE(r.contains(k)) << k;
    for (const char* a : {"0", "60", "85"}) EXPECT_GE(r["albedo_rel_err"][a].get<double>(), 0.0);
  }
  EXPECT_GT(j["resolutions"][1]["bytes"].get<double>(), j["resolutions"][0]["bytes"].get<double>());
}

}  // namespace nefbm

namespace nefbm {

// Each malformed option or environment value is refused with exit status 2
// and a message naming it, not read as a default or wrapped around.
TEST(Cli, MalformedOptionsAreRefusedNamingTheOption) {
  const test::TempDir d("cli_options");
  const std::string job = std::string(NEFBM_SOURCE_DIR) + "/jobs/quickstart.yaml";
  const std::string furnace = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/furnace.yaml";
  const std::string out = " --out " + d.path + "/x.exr";
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases{
      {"plan " + job + " --shard ''", "--shard: expected I/N"},
      {"plan " + job + " --shard ' 0/3'", "--shard: expected I/N"},
      {"plan " + job + " --shard 0/3x", "--shard: expected I/N"},
      {"--results " + d.path + " run " + job + " --run-id ''", "--run-id: '' names a folder"},
      {"--results " + d.path + " run " + job + " --run-id \"$(printf 'a\\nb')\"", "--run-id: 'a\\x0ab' names a folder"},  // the newline shown escaped
      {"--results " + d.path + " render " + furnace + " --spp 1 --seed -1" + out, "--seed: Value -1 not in range"},
      {"--results " + d.path + " render " + furnace + " --spp 1 --max-depth 65" + out, "--max-depth: must lie in [1, 64]"},
      {"--results " + d.path + " render " + d.path + " --spp 1" + out, d.path + ": is a folder, not a file"},
      {"energy --material 0221 --channel G --theta-i 0,,10", "--theta-i: expected angles"},
      {"energy --material 0221 --channel G --theta-i ''", "--theta-i: expected angles"},
      {"energy --material 0221 --channel G --seed -2", "--seed: Value -2 not in range"},
      {"eval --material 0221 --channel G --geometry " + d.path, "--geometry: is a folder"},
      {"--results " + d.path + " submit " + job + " --shards 2 --time 'two hours' --dry-run", "--time: expected a Slurm time limit"},
      {"--results " + d.path + " submit " + job + " --shards 2 --mem lots --dry-run", "--mem: expected a memory size"},
      {"--results '' materials", "--results: must not be empty"},
      {"--catalog '' materials", "--catalog: must not be empty"},
      {"--results " + d.path + " submit " + job + " --shards 2 --mem 8GB --dry-run", "--mem: expected a memory size"},
      // Integers are decimal, as in a job spec (CLI11 alone reads 0x10 as 16).
      {"--results " + d.path + " render " + furnace + " --spp 0x10" + out, "<command line>: --spp: expected a decimal integer"},
      {"--results " + d.path + " render " + furnace + " --spp 1e2" + out, "--spp: expected a decimal integer"},
      {"--results " + d.path + " render " + furnace + " --spp 1 --seed 0b1" + out, "--seed: expected a decimal integer"},
      {"--results " + d.path + " run " + job + " --threads 0x2", "--threads: expected a decimal integer"},
      {"eval --material 0221 --channel G --theta-i 0x1p4 --theta-r 0 --phi 0", "--theta-i: expected a decimal number"},
      {"plan " + job + " --shard 0/65537", "--shard: expected I/N with 0 <= I < N <= 65536"},
      {"--results " + d.path + " submit " + job + " --shards 65537 --dry-run", "--shards: must lie in [1, 65536]"},
  };
  for (const Case& c : cases) {
    const auto r = run_nefbm(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\nwant: " << c.says << "\ngot: " << r.err;
  }
  // 010 is ten, as a job spec reads it (CLI11 alone reads 8): 10 samples a pixel.
  const auto ten = run_nefbm("--results " + d.path + " render " + furnace + " --spp 010 --json" + out);
  ASSERT_EQ(ten.status, 0) << ten.err;
  EXPECT_EQ(json::parse(ten.out)["samples"], 10 * 64 * 64);
  // The caps' environment numbers read as a job spec's: no C hexadecimal, no spaces.
  for (const char* bad : {"abc", "0x1p4", "' 4'"}) {
    const auto memory = std::system(("NEFBM_MAX_MEMORY_GB=" + std::string(bad) + " " + std::string(NEFBM_BIN) +
                                     " tabulate --material 0221 --channel G --resolution 4x4x8 --no-cache >/dev/null 2>&1").c_str());
    EXPECT_EQ(memory >> 8, 2) << bad;
  }
  // --theta-i reads a number as the other options do: a leading + is a sign.
  EXPECT_EQ(run_nefbm("energy --material 0221 --channel G --theta-i +10 --json").status, 0);
}

TEST(Cli, RequestsOverTheResourceCapsAreRefusedUpFront) {
  // A 4096^3 table would need about 2.5 TiB: refused with its estimate, at once.
  const auto t = test::run_nefbm("tabulate --material 0221 --channel G --resolution 4096x4096x4096");
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("GiB of memory"), std::string::npos) << t.err;
  // Both caps raised past the machine: a named failure (exit 1), no internal
  // error. (Under ASan an allocation that large is the sanitizer's to report:
  // its operator new stops the process rather than throw std::bad_alloc.)
#if !defined(__SANITIZE_ADDRESS__)
  const auto raised = test::run_shell("NEFBM_MAX_MEMORY_GB=1e9 NEFBM_MAX_SAMPLES=1e30 " + std::string(NEFBM_BIN) +
                                      " tabulate --material 0221 --channel G --resolution 4096x4096x4096 --no-cache");
  EXPECT_EQ(raised.status, 1) << raised.err;
  EXPECT_NE(raised.err.find("nefbm: out of memory"), std::string::npos) << raised.err;
  EXPECT_EQ(raised.err.find("internal error"), std::string::npos) << raised.err;
#endif
  // A 65536 x 65536 image.
  const std::string scene = "/tmp/nefbm_huge_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(scene) << "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 65536, height: 65536}\n"
                          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  const auto r = test::run_nefbm("render " + scene + " --spp 1 --out /tmp/nefbm_huge.exr");
  std::remove(scene.c_str());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the image"), std::string::npos) << r.err;
  // The cap is configurable.
  const auto small = test::run_nefbm("tabulate --material 0221 --channel G --resolution 64x64x128 --no-cache");
  EXPECT_EQ(small.status, 0);
  EXPECT_EQ(std::system(("NEFBM_MAX_MEMORY_GB=0.001 " + std::string(NEFBM_BIN) +
                         " tabulate --material 0221 --channel G --resolution 64x64x128 --no-cache >/dev/null 2>&1").c_str()) >> 8, 2);
  // A job counts its convergence report's renders too: a 1-spp scene whose
  // report renders a 2^24-spp reference (1.8e13 samples) is over the cap of
  // 1e12. A white furnace's reference is analytic: it renders nothing and
  // counts nothing.
  const test::TempDir d("caps");
  const std::string job = d.path + "/job.yaml";
  const std::string head = "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 1024, height: 1024}\n"
                           "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n";
  std::ofstream(d.path + "/lit.yaml") << head << "lights: [{type: environment, radiance: [1, 1, 1]}, "
                                                 "{type: sun, direction: [0, 0, 1], irradiance: [1, 1, 1]}]\n";
  std::ofstream(d.path + "/furnace.yaml") << head << "lights: [{type: environment, radiance: [1, 1, 1]}]\n";
  for (const std::string scene : {"lit", "furnace"}) {
    std::ofstream(job) << "job: caps\nscenes:\n  - {scene: " << scene << ".yaml, spp: 1}\n"
                       << "reports:\n  - {kind: convergence, scenes: [" << scene << "], reference_spp: 16777216}\n";
    const auto v = test::run_nefbm("validate " + job);
    EXPECT_EQ(v.status, scene == "lit" ? 2 : 0) << scene << ": " << v.err;
    if (scene == "lit") {
      EXPECT_NE(v.err.find("samples, over the cap"), std::string::npos) << v.err;
    } else {  // 1024^2 at 1 spp, and each of the four strategies under both samplers to 64 spp: 1024^2 x 513
      EXPECT_NE(v.out.find("5.38e+08 samples"), std::string::npos) << v.out;
    }
  }
}

}  // namespace nefbm
