// history.json and history.csv of a job: one row a finished run, its changes
// against its baseline, and the plot on report.html.

#include "run_history.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reports/csv.h"
#include "support/run_command.h"
#include "support/temp_files.h"
#include "util/error.h"

namespace nefbm {

namespace {

const std::string kScenes = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/";

void run(const test::TempDir& d, const std::string& id, int seed, int max_depth) {
  test::write_bytes(d.path + "/job.yaml", "job: hist\nseed: " + std::to_string(seed) + "\ncompare_to: previous\nscenes:\n  - scene: " +
                                              kScenes + "standard-object.yaml\n    spp: 4\n    max_depth: " + std::to_string(max_depth) + "\n");
  const auto r = test::run_nefbm("--results " + d.path + "/results run " + d.path + "/job.yaml --run-id " + id);
  ASSERT_EQ(r.status, 0) << r.err;
}

}  // namespace

TEST(RunHistory, EachRunAddsItsRowWithItsChangesAndThePagePlotsThem) {
  test::TempDir d("run_history");
  const std::string job_dir = d.path + "/results/hist";
  run(d, "r1", 1, 5);
  run(d, "r2", 2, 5);
  run(d, "r3", 3, 1);  // direct light only: the image changes
  std::vector<HistoryRow> rows = read_run_history(job_dir);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].run_id, "r1");
  EXPECT_FALSE(rows[0].changes.has_value()) << "no baseline for the first run";
  ASSERT_TRUE(rows[1].changes.has_value());
  EXPECT_EQ(*rows[1].changes, 0);
  EXPECT_EQ(rows[1].baseline, "r1");
  ASSERT_TRUE(rows[2].changes.has_value());
  EXPECT_EQ(*rows[2].changes, 1);
  EXPECT_EQ(rows[2].images, 1);
  EXPECT_DOUBLE_EQ(rows[2].samples, 128.0 * 128 * 4);
  EXPECT_GT(rows[2].seconds, 0);
  EXPECT_TRUE(rows[2].ok);

  const auto csv = parse_csv(test::read_bytes(job_dir + "/history.csv"));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0][0], "run_id");
  EXPECT_EQ(csv[3][0], "r3");
  EXPECT_EQ(csv[3][6], "1");
  EXPECT_EQ(csv[1][6], "");

  // The same run id again replaces its row.
  run(d, "r3", 3, 5);
  rows = read_run_history(job_dir);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(*rows[2].changes, 0);

  const std::string page = test::read_bytes(job_dir + "/r3/report.html");
  const size_t history = page.find("<h2>History</h2>");
  ASSERT_NE(history, std::string::npos);
  EXPECT_NE(page.find("<svg", history), std::string::npos);
  EXPECT_NE(page.find("Seconds per run", history), std::string::npos);
}

TEST(RunHistory, AMalformedHistoryIsSaidNamingItsFile) {
  test::TempDir d("run_history_bad");
  test::write_bytes(d.path + "/history.json", "{\"not\": \"an array\"}");
  try {
    read_run_history(d.path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(d.path + "/history.json"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(read_run_history(d.path + "/none").empty());
}

}  // namespace nefbm
