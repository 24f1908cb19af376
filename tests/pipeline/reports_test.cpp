// The reports a job asks for, through the real binary: what each writes,
// that its numbers hold up, that bad report options are refused, and that
// resolution: auto and error-targeted tiles do what they promise.

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "auto_resolution.h"
#include "catalog.h"
#include "io/material_file.h"
#include "job_spec.h"
#include "reports/convergence_report.h"
#include "support/run_command.h"
#include "support/temp_files.h"
#include "table_cache.h"
#include "text_format.h"
#include "tables/table_error.h"

namespace nefbm {

using json = nlohmann::json;
using test::run_nefbm;

namespace {

const std::string kRoot = NEFBM_SOURCE_DIR;

struct Dir : test::SpecDir {
  Dir() : test::SpecDir("reports") {}
};

const std::string kFurnace = "  - scene: " + kRoot + "/configs/scenes/furnace.yaml\n";

// An 8 x 8 scene of one sphere under a uniform sky, of the given material.
std::string one_sphere(const std::string& material) {
  return "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
         "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
         "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: " + material + "}]\n";
}

// Runs job `text` (job: `name`) from d as run id a; its run folder.
std::string run_job(const Dir& d, const std::string& name, const std::string& text) {
  const auto r = run_nefbm("--results " + d.path + "/out run " + d.write("job.yaml", "job: " + name + "\n" + text) + " --run-id a");
  EXPECT_EQ(r.status, 0) << r.err;
  return d.path + "/out/" + name + "/a";
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(cell), cell.clear();
      else cell += c;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(Reports, BadReportOptionsAreRefusedWithTheirLine) {
  const Dir d;
  const std::string head = "job: r\nscenes:\n" + kFurnace + "    spp: 2\nreports:\n";
  struct Case {
    std::string reports, message;
    int line;
  };
  const std::vector<Case> cases{
      {"  - energi\n", "did you mean 'energy'", 6},
      {"  - {kind: energy, max_spp: 4}\n", "unknown key", 6},
      {"  - {kind: convergence, max_spp: 24}\n", "power of two", 6},
      {"  - {kind: convergence, scenes: [furnac]}\n", "did you mean 'furnace'", 6},
      {"  - {kind: convergence, strategies: [mis, mis]}\n", "given twice", 6},
      {"  - {kind: convergence, samplers: [sobol, halton]}\n", "samplers[1]: one of sobol, independent", 6},
      {"  - sweep\n", "needs a sweep over resolution", 6},
      {"  - catalog\n", "for_each_material", 6},
      {"  - energy\n  - energy\n", "given twice", 7},
  };
  for (const Case& c : cases) {
    const auto r = run_nefbm("validate " + d.write("bad.yaml", head + c.reports));
    EXPECT_EQ(r.status, 2) << c.reports;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.reports << r.err;
    EXPECT_NE(r.err.find("bad.yaml:" + std::to_string(c.line) + ":"), std::string::npos) << c.reports << r.err;
  }
  const auto both = run_nefbm("validate " + d.write("b.yaml", "job: r\nscenes:\n" + kFurnace +
                                                           "    spp: 2\n    target_rel_error: 0.1\n"));
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give one of spp, time_budget_s and target_rel_error"), std::string::npos) << both.err;
  const auto cap = run_nefbm("validate " + d.write("c.yaml", "job: r\nscenes:\n" + kFurnace + "    spp: 2\n    max_spp: 8\n"));
  EXPECT_EQ(cap.status, 2);
  EXPECT_NE(cap.err.find("max_spp caps target_rel_error"), std::string::npos) << cap.err;
}

TEST(Reports, EnergyStabilityAndConvergenceHoldUp) {
  const Dir d;
  const std::string job = d.write(
      "job.yaml", "job: r\nmaterials:\n  - id: \"0901\"\n    resolution: {R: 20x20x40, G: 20x20x40, B: 16x16x32}\nscenes:\n" + kFurnace +
                      "    spp: 8\n    max_depth: 2\n    for_each_material: [\"0901\"]\n"
                      "reports:\n  - energy\n  - stability\n"
                      "  - {kind: convergence, max_spp: 32, strategies: [mis, cosine], scenes: [furnace-0901]}\n");
  const auto r = run_nefbm("--results " + d.path + "/out run " + job + " --run-id a");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string run = d.path + "/out/r/a";
  for (const char* kind : {"energy", "stability", "convergence"}) {
    const json s = json::parse(std::ifstream(run + "/reports/" + std::string(kind) + "/summary.json"));
    EXPECT_EQ(s["kind"], kind);
    for (const json& sec : s["sections"])
      for (const char* list : {"figures", "tables", "data"})
        for (const json& f : sec[list])
          EXPECT_TRUE(std::filesystem::exists(run + "/reports/" + kind + "/" + f["file"].get<std::string>()))
              << kind << " " << f["file"];
  }
  // The alias sampler's albedo agrees with the table's, within its error.
  // Rendered with the model's values, a material's albedo is the model's
  // whatever its table (these coarse tables are up to 20% off): the estimate
  // through the tables' density agrees with it within its error.
  const json energy = json::parse(std::ifstream(run + "/reports/energy/energy.json"));
  ASSERT_EQ(energy.size(), 3u);
  for (const json& ch : energy)
    for (const json& row : ch["rows"]) {
      if (row["theta_i"].get<double>() > 80) continue;
      EXPECT_NEAR(row["albedo_sampled"].get<double>(), row["albedo_table"].get<double>(),
                  5 * row["albedo_sampled_stderr"].get<double>() + 1e-3)
          << ch["channel"] << " " << row["theta_i"];
      EXPECT_NEAR(row["albedo_model_values"].get<double>(), row["albedo"].get<double>(),
                  5 * row["albedo_model_values_stderr"].get<double>() + 1e-3)
          << ch["channel"] << " " << row["theta_i"];
      EXPECT_GE(row["model_values_rel_variance"].get<double>(), 0.0);
    }
  // The table's albedo error per material, channel and angle, as energy.json
  // has it, and the grazing figures explained: the model's gain, the table's error.
  const json errors = json::parse(std::ifstream(run + "/reports/energy/table_error.json"));
  ASSERT_EQ(errors.size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(errors[c]["channel"], energy[c]["channel"]);
    EXPECT_EQ(errors[c]["resolution"], energy[c]["resolution"]);
    for (const json& row : energy[c]["rows"]) {
      const double want = row["albedo_table"].get<double>() / row["albedo"].get<double>() - 1.0;
      EXPECT_NEAR(row["table_error"].get<double>(), want, 1e-12);
      char key[32];
      std::snprintf(key, sizeof key, "table_error_%g", row["theta_i"].get<double>());
      EXPECT_NEAR(errors[c][key].get<double>(), want, 1e-3 * std::abs(want) + 1e-9) << key;
    }
  }
  {
    const json s = json::parse(std::ifstream(run + "/reports/energy/summary.json"));
    bool explained = false;
    for (const json& sec : s["sections"])
      explained |= sec["text"].get<std::string>().find("the model's grazing gain") != std::string::npos &&
                   sec["text"].get<std::string>().find("that is table error") != std::string::npos;
    EXPECT_TRUE(explained) << "0901's coarse table is far off at grazing: the report says which part is whose";
  }
  // The stability report gives the same figures at 80-89.9 deg, per channel,
  // with the model's gain from normal incidence, and says for each G angle
  // what is the model's gain and what is table error.
  {
    const json grazing = json::parse(std::ifstream(run + "/reports/stability/grazing.json"));
    std::set<double> angles;
    for (const json& g : grazing) {
      const auto found = std::find_if(energy.begin(), energy.end(), [&](const json& e) { return e["channel"] == g["channel"]; });
      ASSERT_NE(found, energy.end()) << g["channel"];
      const json& ch = *found;
      EXPECT_EQ(g["material"], "0901");
      EXPECT_EQ(g["resolution"], ch["resolution"]);
      const double th = g["theta_i"].get<double>();
      EXPECT_GE(th, 80.0);
      if (g["channel"] == "G") angles.insert(th);
      for (const json& row : ch["rows"]) {
        if (row["theta_i"].get<double>() != th) continue;
        EXPECT_NEAR(g["albedo"].get<double>(), row["albedo"].get<double>(), 1e-8 * row["albedo"].get<double>()) << th;
        EXPECT_NEAR(g["albedo_table"].get<double>(), row["albedo_table"].get<double>(), 1e-8 * row["albedo"].get<double>());
        EXPECT_NEAR(g["table_error"].get<double>(), row["table_error"].get<double>(), 1e-5) << th;
        EXPECT_NEAR(g["gain_from_normal"].get<double>(), row["albedo"].get<double>() / ch["rows"][0]["albedo"].get<double>(),
                    1e-5 * g["gain_from_normal"].get<double>()) << th;
      }
    }
    EXPECT_EQ(angles, (std::set<double>{80, 85, 87, 88, 89, 89.5, 89.9}));
    const json s = json::parse(std::ifstream(run + "/reports/stability/summary.json"));
    std::string text;
    for (const json& sec : s["sections"]) text += sec["text"].get<std::string>();
    for (double th : angles) {
      const std::string at = format("At %g deg the model's albedo is ", th);
      const size_t p = text.find(at);
      ASSERT_NE(p, std::string::npos) << at;
      const std::string sentence = text.substr(p, text.find("that is table error.", p) - p);
      EXPECT_NE(sentence.find("the model's own grazing gain"), std::string::npos) << sentence;
    }
  }
  // A channel is warned of exactly when its table is more than 5% off the
  // model at some angle up to 85 deg, wherever that is (at 16x16x32 this
  // paint's narrow lobe is more than 5% off from 70 deg, not at 60 deg).
  const json summary = json::parse(std::ifstream(run + "/reports/energy/summary.json"));
  int warned = 0;
  for (const json& ch : energy) {
    double worst = 0.0;
    for (const json& row : ch["rows"])
      if (row["theta_i"].get<double>() <= 85)
        worst = std::max(worst, std::abs(row["albedo_table"].get<double>() / row["albedo"].get<double>() - 1.0));
    const std::string says = ch["channel"].get<std::string>() + ": the " + ch["resolution"].get<std::string>() +
                             " table's albedo is more than 5% off";
    bool flagged = false;
    for (const json& f : summary["flags"]) flagged |= f["text"].get<std::string>().find(says) != std::string::npos;
    EXPECT_EQ(flagged, worst > 0.05) << ch["channel"] << " worst " << worst;
    warned += flagged;
  }
  EXPECT_EQ(warned, 3) << "these coarse tables of a narrow lobe are each off somewhere";
  // An albedo above 1 is warned of exactly when it begins below 85 deg (at 85
  // and beyond it is the model's known grazing gain, counted in the summary).
  for (const json& ch : energy) {
    double first = -1;
    for (const json& row : ch["rows"])
      if (first < 0 && row["albedo"].get<double>() > 1.0) first = row["theta_i"].get<double>();
    bool flagged = false;
    for (const json& f : summary["flags"])
      flagged |= f["text"].get<std::string>().find(ch["channel"].get<std::string>() + ": albedo exceeds 1 below 85 deg") !=
                 std::string::npos;
    EXPECT_EQ(flagged, first >= 0 && first < 85) << ch["channel"] << " first above 1 at " << first;
  }
  // Against the furnace's analytic answer, relMSE falls as 1/spp for
  // independent samples. Stratified ones start lower and fall at least as
  // fast overall (cosine sampling of this narrow lobe is heavy-tailed: its
  // sobol curve starts well below and meets independent's), so at max_spp
  // sobol is no worse, within noise.
  for (const auto& row : read_csv(run + "/reports/convergence/fits.csv")) {
    if (row[0] == "scene") continue;
    const double slope = std::stod(row[3]);
    EXPECT_LT(slope, row[2] == "independent" ? -0.7 : -0.4) << row[1] << " " << row[2];
    EXPECT_GT(slope, row[2] == "independent" ? -1.5 : -2.5) << row[1] << " " << row[2];
  }
  std::map<std::string, double> last;  // strategy + sampler: relMSE at max_spp
  for (const auto& row : read_csv(run + "/reports/convergence/convergence.csv"))
    if (row[0] != "scene" && row[3] == "32") last[row[1] + " " + row[2]] = std::stod(row[5]);
  ASSERT_EQ(last.size(), 4u);
  // Under mis sobol is no worse. Cosine sampling of this narrow lobe is not
  // compared at one spp: its relMSE there is set by a few rare hits of the
  // lobe under either sampler and moves by more than a factor of 1.5 with the
  // table's layout or the seed, so only its slopes (above) are held.
  EXPECT_LT(last["mis sobol"], 1.5 * last["mis independent"]);
  // Every table also as JSON, numbers as numbers.
  const json fits = json::parse(std::ifstream(run + "/reports/convergence/fits.json"));
  ASSERT_EQ(fits.size(), 4u);  // each strategy under each sampler
  EXPECT_TRUE(fits[0]["slope_relmse_vs_spp"].is_number());
  EXPECT_EQ(fits[1]["strategy"], "mis");
  EXPECT_EQ(fits[1]["sampler"], "independent");
  EXPECT_EQ(fits[2]["strategy"], "cosine");
  EXPECT_EQ(fits[2]["sampler"], "sobol");
  // The samplers compared at equal time, in a sentence a strategy.
  int sentences = 0;
  const json convergence = json::parse(std::ifstream(run + "/reports/convergence/summary.json"));
  for (const json& line : convergence["summary"])
    sentences += line.get<std::string>().find("sobol's relMSE is") != std::string::npos;
  EXPECT_EQ(sentences, 2);
  // Every figure a number, or null where it does not exist (a target never
  // reached): no "0.227 s (extrapolated)" or "not reached" text.
  for (const json& row : fits)
    for (const auto& [key, value] : row.items())
      if (key != "scene" && key != "strategy" && key != "sampler") {
        EXPECT_TRUE(value.is_number() || value.is_null()) << key << " " << value;
      }
  const json stats = json::parse(std::ifstream(run + "/furnace-0901/render.json"));
  EXPECT_EQ(stats["spp"], 8);
  // The furnace's energy balance is its mean albedo: below 1 for this paint.
  const auto balance = read_csv(run + "/reports/stability/energy_balance.csv");
  ASSERT_GE(balance.size(), 2u);
  EXPECT_GT(std::stod(balance[1][5]), 0.0);
  EXPECT_LT(std::stod(balance[1][5]), 1.0);
  const auto renders = read_csv(run + "/reports/stability/renders.csv");
  ASSERT_EQ(renders.size(), 2u);
  EXPECT_EQ(renders[1][2], "0");  // no non-finite samples
  // Each JSON table typed by column: a catalog id stays text ("0901", not
  // 901.0), a count is an integer, a value that does not exist is null.
  const json overview = json::parse(std::ifstream(run + "/reports/energy/overview.json"));
  ASSERT_EQ(overview.size(), 3u);
  EXPECT_EQ(overview[0]["material"], "0901");
  EXPECT_TRUE(overview[0]["albedo_85"].is_number_float());
  for (const char* k : {"first_above_1_deg", "first_above_dhr_deg", "first_surface_above_1_deg", "dhr"})
    EXPECT_TRUE(overview[0][k].is_number() || overview[0][k].is_null()) << k << " " << overview[0][k];
  const json materials = json::parse(std::ifstream(run + "/reports/stability/materials.json"));
  EXPECT_EQ(materials[0]["material"], "0901");
  EXPECT_TRUE(materials[0]["rows"].is_number_integer()) << materials[0]["rows"];
  const json balance_json = json::parse(std::ifstream(run + "/reports/stability/energy_balance.json"));
  ASSERT_FALSE(balance_json.empty());
  for (const json& b : balance_json) {
    EXPECT_TRUE(b["bounce"].is_number_integer()) << b["bounce"];
    EXPECT_TRUE(b["vertices"].is_number_integer()) << b["vertices"];
  }
  // A bounce counts every later one only at the last bounce tracked, which
  // these depth-2 paths do not reach.
  for (const json& b : balance_json) EXPECT_EQ(b["and_later"], 0) << b["bounce"];
  const json renders_json = json::parse(std::ifstream(run + "/reports/stability/renders.json"));
  EXPECT_TRUE(renders_json[0]["samples"].is_number_integer());
  EXPECT_TRUE(renders_json[0]["worst_firefly_x"].is_number_integer() || renders_json[0]["worst_firefly_x"].is_null());

  // A rerun takes every report from the cache, byte for byte.
  const auto again = run_nefbm("--results " + d.path + "/out run " + job + " --run-id b");
  ASSERT_EQ(again.status, 0) << again.err;
  for (const char* f : {"convergence/fits.csv", "energy/energy.json", "stability/renders.csv"})
    EXPECT_EQ(test::slurp(run + "/reports/" + f), test::slurp(d.path + "/out/r/b/reports/" + f)) << f;
  const json manifest = json::parse(std::ifstream(d.path + "/out/r/b/manifest.json"));
  for (const json& a : manifest["artifacts"])
    if (a["kind"] == "report") {
      EXPECT_EQ(a["status"], "cached") << a["label"];
    }
}

// A convergence report renders with the job's seed and each scene's depth,
// under the scene's name, against a reference of the scene's reference_spp:
// its key changes with each of them, so an edited job never reuses it.
TEST(Reports, TheConvergenceKeyCoversWhatTheReportRendersWith) {
  const Dir d;
  d.write("box.yaml", one_sphere("{lambert: [0.5, 0.5, 0.5]}"));
  const auto key = [&](const std::string& seed, const std::string& scene) {
    const std::string job = d.write("job.yaml", "job: k\nseed: " + seed + "\nscenes:\n  - scene: box.yaml\n    spp: 1\n" + scene +
                                                    "reports:\n  - {kind: convergence, max_spp: 4}\n");
    const auto r = run_nefbm("plan " + job + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    const json plan = json::parse(r.out);
    for (const json& n : plan["nodes"])
      if (n["kind"] == "report") return n["key"].get<std::string>();
    return std::string();
  };
  const std::string base = key("1", "");
  ASSERT_FALSE(base.empty());
  EXPECT_EQ(key("1", "    sampling: cosine\n"), base);  // the report picks its own strategies
  for (const auto& [seed, scene] : std::vector<std::pair<std::string, std::string>>{
           {"2", ""}, {"1", "    max_depth: 1\n"}, {"1", "    reference: {spp: 64}\n"}, {"1", "    name: renamed\n"}})
    EXPECT_NE(key(seed, scene), base) << seed << " " << scene;
}

// Two scenes of one geometry (one file, two depths) are two sections of a
// convergence report, each measured at its own depth.
TEST(Reports, ConvergenceMeasuresEveryListedSceneEvenWhenTwoShareAGeometry) {
  const Dir d;
  d.write("box.yaml", one_sphere("{lambert: [0.5, 0.5, 0.5]}"));
  const std::string run = run_job(d, "two", "scenes:\n  - {scene: box.yaml, name: shallow, spp: 1, max_depth: 1}\n"
                                            "  - {scene: box.yaml, name: deep, spp: 1, max_depth: 4}\n"
                                            "reports:\n  - {kind: convergence, max_spp: 4, strategies: [mis], scenes: [shallow, deep]}\n");
  std::set<std::string> scenes;
  for (const auto& row : read_csv(run + "/reports/convergence/convergence.csv"))
    if (row[0] != "scene") scenes.insert(row[0]);
  EXPECT_EQ(scenes, (std::set<std::string>{"shallow", "deep"}));
}

// Two material files with one id (a catalog material and a local variant)
// are two materials in every report: neither's figures overwrite the
// other's, and the variant is told apart by a hash of its bytes.
TEST(Reports, TwoMaterialFilesWithOneIdAreTwoMaterials) {
  const Dir d;
  // Another file of the same id: its bytes differ by a comment.
  const std::string variant = test::read_bytes(kRoot + "/configs/materials/0221-red-dirt.yaml") + "\n# a local variant\n";
  d.write("v0221.yaml", variant);
  d.write("pair.yaml", "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 8, height: 8}\n"
                       "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                       "objects:\n  - {type: sphere, center: [-1, 0, 0], radius: 0.5, material: \"0221\"}\n"
                       "  - {type: sphere, center: [1, 0, 0], radius: 0.5, material: {file: v0221.yaml}}\n");
  const std::string run = run_job(d, "ids", "scenes:\n  - {scene: pair.yaml, spp: 1}\nreports: [energy, brdf]\n");
  const json energy = json::parse(std::ifstream(run + "/reports/energy/energy.json"));
  std::set<std::string> names;
  for (const json& ch : energy) names.insert(ch["material"].get<std::string>());
  ASSERT_EQ(names.size(), 2u);
  for (const std::string& n : names) {
    EXPECT_EQ(n.rfind("0221-", 0), 0u) << n;  // both told apart: neither is the bare id
    EXPECT_EQ(n.size(), 4u + 1u + 8u) << n;
    EXPECT_TRUE(std::filesystem::exists(run + "/reports/energy/albedo_" + n + ".svg")) << n;
  }
}

// The contact sheet names the scene as the job does (its name:), which is
// in the report's key, not by its file's name.
TEST(Reports, TheContactSheetNamesTheSceneAsTheJobDoes) {
  const Dir d;
  d.write("studio.yaml", one_sphere("\"0221\""));
  const std::string run = run_job(d, "sheet", "materials:\n  - {all: true, resolution: 8x8x16}\n"
                                              "scenes:\n  - {scene: studio.yaml, name: standard, spp: 1, for_each_material: [\"0221\", \"0901\"]}\n"
                                              "reports: [catalog]\n");
  const std::string summary = test::slurp(run + "/reports/catalog/summary.json");
  EXPECT_NE(summary.find("2 materials, each rendered on the scene standard."), std::string::npos) << summary;
}

TEST(Reports, ErrorTargetedTilesStopAtTheTargetOrTheCap) {
  const Dir d;
  const std::string job = d.write("job.yaml", "job: t\nscenes:\n" + kFurnace +
                                                  "    target_rel_error: 0.02\n    max_spp: 256\n    tile: 16\n"
                                                  "reports: [stability]\n");
  const auto r = run_nefbm("--results " + d.path + "/out run " + job + " --run-id a");
  ASSERT_EQ(r.status, 0) << r.err;
  const json tiles = json::parse(std::ifstream(d.path + "/out/t/a/furnace/tiles.json"));
  ASSERT_EQ(tiles.size(), 16u);  // 64 x 64 in 16-pixel tiles
  int below_cap = 0;
  for (const json& t : tiles) {
    const std::string why = t["stopped"];
    if (why == "target") {
      EXPECT_LE(t["rel_error"].get<double>(), 0.02);
    }
    if (why == "cap") {
      EXPECT_EQ(t["spp"], 256);
    }
    below_cap += t["spp"].get<int>() < 256;
  }
  EXPECT_GT(below_cap, 0);  // the background tiles are exact at once
  const json s = json::parse(std::ifstream(d.path + "/out/t/a/reports/stability/summary.json"));
  bool picture = false;
  for (const json& f : s["sections"][0]["figures"]) picture = picture || f["file"] == "tile_spp_0.png";
  EXPECT_TRUE(picture);
  EXPECT_TRUE(std::filesystem::exists(d.path + "/out/t/a/reports/stability/tile_spp_0.png"));
}

TEST(Reports, AutoResolutionTakesTheSmallestThatMeetsTheTarget) {
  const Dir d;
  const std::string job = d.write("job.yaml", "job: auto\nmaterials:\n  - id: \"0221\"\n    resolution: auto\n"
                                              "scenes:\n" + kFurnace + "    spp: 1\n");
  const std::string catalog = kRoot + "/configs/materials";
  JobSpec j = load_job_spec(job, catalog);
  const std::vector<std::string> lines = resolve_auto_resolutions(j, catalog, d.path + "/cache");
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_TRUE(j.auto_resolutions.count("0221"));
  const LoadedMaterial m = load_material_file(shared_catalog(catalog).find("0221", {"test", 1, 1}, "id").path);
  const std::vector<Resolution> ladder{{10, 10, 20}, {20, 20, 40}, {40, 40, 80}, {80, 80, 160}};
  for (int c = 0; c < 3; ++c) {
    const Channel& ch = default_channels()[c];
    const Resolution chosen = j.auto_resolutions["0221"][c];
    const auto at = [&](const Resolution& r) {
      return max_albedo_error(m.material, m.material.weights_for(ch), *TableCache("").get(m.material, ch, r, false).table,
                              kAutoResolutionMaxTheta);
    };
    const auto it = std::find(ladder.begin(), ladder.end(), chosen);
    ASSERT_NE(it, ladder.end());
    if (it + 1 != ladder.end()) {
      EXPECT_LE(at(chosen), kAutoResolutionTarget) << ch.name;
    }
    if (it != ladder.begin()) {
      EXPECT_GT(at(*(it - 1)), kAutoResolutionTarget) << ch.name;
    }
  }
}

TEST(Reports, SweepRecommendsAResolutionThatMeetsItsTarget) {
  const Dir d;
  const std::string job = d.write("job.yaml", "job: s\nscenes:\n" + kFurnace + "    spp: 4\n    max_depth: 1\n"
                                              "sweep: {resolution: [10x10x20, 20x20x40, 40x40x80]}\n"
                                              "reports: [{kind: sweep, albedo_error: 0.02}, stability]\n");
  const auto r = run_nefbm("--results " + d.path + "/out run " + job + " --run-id a");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string dir = d.path + "/out/s/a/reports/sweep";
  const json rec = json::parse(std::ifstream(dir + "/recommended.json"));
  ASSERT_TRUE(rec.contains("0221"));
  const auto rows = read_csv(dir + "/sweep.csv");
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
  };
  // bytes as tabulate gives them: the table with its alias maps.
  for (const auto& row : rows)
    if (row[0] != "material") {
      const Resolution res = *parse_resolution(row[2]);
      EXPECT_EQ(std::stoul(row[column("table_bytes")]), BrdfTable::bytes_for(res)) << row[2];
      EXPECT_EQ(std::stoul(row[column("bytes")]), BrdfTable::bytes_for(res) + TableSampler::bytes_for(res)) << row[2];
    }
  for (const char* ch : {"R", "G", "B"}) {
    if (rec["0221"][ch].is_null()) continue;
    const std::string chosen = rec["0221"][ch];
    for (const auto& row : rows)
      if (row[1] == ch && row[2] == chosen) {
        EXPECT_LE(std::stod(row[column("albedo_err_max")]), 0.02) << ch;
      }
  }
  const auto renders = read_csv(dir + "/renders.csv");
  EXPECT_EQ(renders.size(), 3u);  // two resolutions against the finest
  // The stability report describes the tables of every resolution rendered
  // (and no other: the job's own 40x40x80 default is one of them here).
  std::multiset<std::string> described;
  for (const auto& row : read_csv(d.path + "/out/s/a/reports/stability/materials.csv"))
    if (row[0] != "material") described.insert(row[2]);
  EXPECT_EQ(described, (std::multiset<std::string>{"10x10x20", "10x10x20", "10x10x20", "20x20x40", "20x20x40",
                                                   "20x20x40", "40x40x80", "40x40x80", "40x40x80"}));
}

// Resolutions too close for a glossy lobe's error to halve (0901's, from
// 18x18x36 to 20x20x40): the sweep says that its error does not fall, with
// the errors at both ends.
TEST(Reports, SweepSaysWhenTheErrorDoesNotFallWithResolution) {
  const Dir d;
  const std::string run = run_job(d, "s", "scenes:\n" + kFurnace + "    spp: 1\n    max_depth: 1\n"
                                          "    for_each_material: [\"0901\"]\n"
                                          "sweep: {resolution: [18x18x36, 20x20x40]}\nreports: [{kind: sweep}]\n");
  const json summary = json::parse(std::ifstream(run + "/reports/sweep/summary.json"));
  int flat = 0;
  for (const json& f : summary["flags"]) {
    const std::string t = f["text"];
    if (t.find("the error does not fall with resolution") == std::string::npos) continue;
    ++flat;
    EXPECT_EQ(t.substr(0, 5), "0901 ") << t;
    EXPECT_NE(t.find(" at 18x18x36, "), std::string::npos) << t;
    EXPECT_NE(t.find(" at 20x20x40)"), std::string::npos) << t;
  }
  EXPECT_EQ(flat, 3);  // each channel
  EXPECT_EQ(summary["summary"][0], "1 material swept over 2 resolutions; recommendations in recommended.json.");
}

// The sweep covers the job's materials: entries as well as the scenes'.
TEST(Reports, SweepCoversTheJobsMaterialsAndTheScenes) {
  const Dir d;
  const std::string run = run_job(d, "s", "materials:\n  - id: \"0901\"\n    resolution: 40x40x80\n"
                                          "scenes:\n" + kFurnace + "    spp: 1\n    max_depth: 1\n"
                                          "sweep: {resolution: [10x10x20, 20x20x40]}\nreports: [sweep]\n");
  std::multiset<std::string> rows;
  for (const auto& row : read_csv(run + "/reports/sweep/sweep.csv"))
    if (row[0] != "material") rows.insert(row[0] + " " + row[2]);
  EXPECT_EQ(rows.count("0901 10x10x20"), 3u);
  EXPECT_EQ(rows.count("0901 20x20x40"), 3u);
  EXPECT_EQ(rows.count("0221 10x10x20"), 3u);  // the furnace's material
  EXPECT_EQ(rows.size(), 12u);
  const json summary = json::parse(std::ifstream(run + "/reports/sweep/summary.json"));
  EXPECT_EQ(summary["summary"][0], "2 materials swept over 2 resolutions; recommendations in recommended.json.");
}

}  // namespace nefbm
