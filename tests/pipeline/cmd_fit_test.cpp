// nefbm fit driven as a user would: refusals with exit status 2, the file it
// writes used by other commands, the report, the same bytes on every run.

#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reference_fit.h"
#include "support/make_reference.h"
#include "support/measurement_protocol.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

const Reference& truth() {
  static const Reference r(test::params(FirstSurface::cauchy(0.3, 0.2), 1.5, 0.0, 0.04, 0.01, 25, 45));
  return r;
}

std::string protocol_file(const std::string& dir) {
  const std::string path = dir + "/sample.csv";
  test::write_bytes(path, test::protocol_csv(truth(), test::protocol_geometries(), 0.02, 7));
  return path;
}

// The protocol's rows of one class, counted by source angle |theta_i|.
std::map<double, int> rows_per_source(RowClass cls) {
  std::map<double, int> n;
  for (const SignedGeometry& g : test::protocol_geometries())
    if (classify_row(g) == cls) ++n[std::fabs(g.theta_i.value)];
  return n;
}

size_t circles(const std::string& svg) {
  size_t n = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++n;
  return n;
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
  // A point mark for each measured row of the class, and one for each points
  // series in the legend: a scan a source angle in the specular plot, one in
  // each fixed-source plot.
  const std::map<double, int> specular = rows_per_source(RowClass::specular), other = rows_per_source(RowClass::other);
  ASSERT_EQ(specular.size(), 8u);
  int specular_rows = 0;
  for (const auto& [source, n] : specular) specular_rows += n;
  EXPECT_EQ(circles(test::read_bytes(dir + "/report/specular_0.55um.svg")), specular_rows + specular.size());
  std::vector<std::string> plots{"near_zero_bistatic_0.55um.svg", "specular_0.55um.svg"};
  ASSERT_EQ(other.size(), 4u);
  for (const auto& [source, n] : other) {
    plots.push_back("fixed_source_0.55um_theta_i_" + shortest_text(source) + ".svg");
    EXPECT_EQ(circles(test::read_bytes(dir + "/report/" + plots.back())), n + 1u) << plots.back();
  }
  EXPECT_EQ(j["plots"].get<std::vector<std::string>>(), plots);
  EXPECT_EQ(nlohmann::json::parse(test::read_bytes(dir + "/report/summary.json"))["plots"].get<std::vector<std::string>>(), plots);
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

TEST(CmdFit, ReportDrawsOnlyTheScansTheFileHolds) {
  const std::string dir = test::temp_dir("cmd_fit", "no_specular");
  std::vector<SignedGeometry> kept;
  for (const SignedGeometry& g : test::protocol_geometries())
    if (classify_row(g) != RowClass::specular && g.theta_i.value != 40.0) kept.push_back(g);
  // Out-of-plane rows join only the table: (30, 30, 170) is specular, yet
  // draws no specular plot.
  int specular = 0;
  for (const SignedGeometry& g : test::out_of_plane_geometries()) kept.push_back(g), specular += classify_row(g) == RowClass::specular;
  ASSERT_EQ(specular, 1);
  test::write_bytes(dir + "/m.csv", test::protocol_csv(truth(), kept, 0.02, 3));
  const auto r = test::run_nefbm("fit --measurements " + dir + "/m.csv --f0 cauchy --fix n=1.5,k=0 --category paint --out " + dir +
                                 "/m.yaml --report " + dir + "/report --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> plots{"near_zero_bistatic_0.55um.svg", "fixed_source_0.55um_theta_i_0.svg",
                                       "fixed_source_0.55um_theta_i_20.svg", "fixed_source_0.55um_theta_i_60.svg"};
  EXPECT_EQ(nlohmann::json::parse(r.out)["plots"].get<std::vector<std::string>>(), plots);
  size_t svgs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/report")) svgs += e.path().extension() == ".svg";
  EXPECT_EQ(svgs, plots.size());
  EXPECT_FALSE(std::filesystem::exists(dir + "/report/specular_0.55um.svg"));
  test::remove_temp_dir(dir);
}

}  // namespace nefbm
