// nefbm fit driven as a user would: refusals with exit status 2, the file it
// writes used by other commands, the report, the same bytes on every run.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/make_reference.h"
#include "support/measurement_protocol.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

std::string protocol_file(const std::string& dir) {
  const Reference truth(test::params(FirstSurface::cauchy(0.3, 0.2), 1.5, 0.0, 0.04, 0.01, 25, 45));
  const std::string path = dir + "/sample.csv";
  test::write_bytes(path, test::protocol_csv(truth, test::protocol_geometries(), 0.02, 7));
  return path;
}

}  // namespace

TEST(CmdFit, BadRowIsExitTwoWithFileLineAndColumn) {
  const std::string dir = test::temp_dir("cmd_fit", "bad_row");
  test::write_bytes(dir + "/m.csv", "wavelength_um,theta_i,theta_r,phi,brdf\n0.55,0,10,0,0.2\n0.55,0,20,0,NaN\n");
  const auto r = test::run_nefbm("fit --measurements " + dir + "/m.csv --category paint --out " + dir + "/x.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "nefbm: " + dir + "/m.csv:3:13: brdf: expected a finite decimal number, got 'NaN'\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.yaml"));
  test::write_bytes(dir + "/m.csv", "wavelength_um,theta_i,theta_r,phi,brdf\n0.55,0,10,0,0.2\n");
  const auto few = test::run_nefbm("fit --measurements " + dir + "/m.csv --category paint --f0 gaussian --out " + dir + "/x.yaml");
  EXPECT_EQ(few.status, 2);
  EXPECT_NE(few.err.find("0.55 um: 1 rows cannot determine 8 free parameters"), std::string::npos) << few.err;
  const auto fix = test::run_nefbm("fit --measurements " + dir + "/m.csv --category paint --fix q=1 --out " + dir + "/x.yaml");
  EXPECT_EQ(fix.status, 2);
  EXPECT_NE(fix.err.find("--fix: expected NAME=VALUE"), std::string::npos) << fix.err;
  test::remove_temp_dir(dir);
}

TEST(CmdFit, FittedFileIsUsedLikeACatalogOneAndItsBytesRepeat) {
  const std::string dir = test::temp_dir("cmd_fit", "round_trip");
  const std::string csv = protocol_file(dir);
  const std::string common = "fit --measurements " + csv + " --f0 cauchy --category paint --id \"9901\" --name Sample";
  const auto r = test::run_nefbm(common + " --out " + dir + "/a.yaml --report " + dir + "/report --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["references"][0]["residuals"]["all"]["rms_log"].get<double>(), 0.03);
  EXPECT_EQ(j["references"][0]["parameters"][0]["name"], "B");
  for (const char* f : {"rows.csv", "rows.json", "out_of_plane.csv", "summary.json", "near_zero_bistatic_0.55um.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/report/" + f)) << f;
  std::filesystem::create_directories(dir + "/elsewhere");
  std::filesystem::copy_file(csv, dir + "/elsewhere/sample.csv");
  const auto again = test::run_nefbm("fit --measurements " + dir + "/elsewhere/sample.csv --f0 cauchy --category paint --id \"9901\" "
                                     "--name Sample --out " + dir + "/b.yaml");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::read_bytes(dir + "/a.yaml"), test::read_bytes(dir + "/b.yaml"));
  const auto eval = test::run_nefbm("eval --material " + dir + "/a.yaml --wavelength 0.55 --theta-i -30 --theta-r 45 --phi 45");
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_GT(nlohmann::json::parse(eval.out)["brdf"].get<double>(), 0.0);
  const auto show = test::run_nefbm("materials show " + dir + "/a.yaml");
  EXPECT_EQ(show.status, 0) << show.err;
  test::remove_temp_dir(dir);
}

}  // namespace nefbm
