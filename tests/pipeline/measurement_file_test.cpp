// The measurement and DHR files of nefbm fit: strict numeric CSV, refused at
// file:line:column naming the column.

#include "measurement_file.h"

#include <cmath>

#include <gtest/gtest.h>

#include "util/error.h"

namespace nefbm {

namespace {

// The what() of the InputError parsing `text` throws, or "" when it parses.
std::string refusal(const std::string& text) {
  try {
    parse_measurements(text, "m.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string dhr_refusal(const std::string& text) {
  try {
    parse_dhr(text, "d.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = "wavelength_um,theta_i,theta_r,phi,brdf\n";

}  // namespace

TEST(MeasurementFile, ReadsRowsWithOptionalSigmaOrWeight) {
  const MeasurementFile m = parse_measurements("# a comment\n" + kHeader + "0.55, -30, 45, 45, 0.269\n\n0.55,3,9,0,1.5\n",
                                               "/some/folder/m.csv");
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.base_name, "m.csv");
  EXPECT_EQ(m.rows[0].line, 3);
  EXPECT_EQ(m.rows[0].theta_i, -30);
  EXPECT_EQ(m.rows[0].brdf, 0.269);
  EXPECT_EQ(m.rows[0].weight, 1.0);
  EXPECT_EQ(m.rows[1].line, 5);
  const MeasurementFile s = parse_measurements("wavelength_um,theta_i,theta_r,phi,brdf,sigma\r\n0.55,0,10,0,1,0.01\r\n", "s.csv");
  EXPECT_EQ(s.rows.at(0).sigma, 0.01);
  const MeasurementFile w = parse_measurements("wavelength_um,theta_i,theta_r,phi,brdf,weight\n0.55,0,10,0,1,4", "w.csv");
  EXPECT_EQ(w.rows.at(0).weight, 4.0);
  EXPECT_TRUE(std::isnan(w.rows.at(0).other_model));
  const MeasurementFile o =
      parse_measurements("wavelength_um,theta_i,theta_r,phi,brdf,sigma,other_model\n0.55,0,10,0,1,0.01,0.9\n", "o.csv");
  EXPECT_EQ(o.rows.at(0).sigma, 0.01);
  EXPECT_EQ(o.rows.at(0).other_model, 0.9);
  EXPECT_EQ(refusal("wavelength_um,theta_i,theta_r,phi,brdf,other_model\n0.55,0,10,0,1,0\n"), "m.csv:2:15: other_model: must be > 0");
  EXPECT_EQ(refusal("wavelength_um,theta_i,theta_r,phi,brdf,other_model,sigma\n").rfind("m.csv:1:1: header:", 0), 0u);
}

TEST(MeasurementFile, ContentHashFollowsTheBytesNotThePath) {
  const std::string text = kHeader + "0.55,0,10,0,1\n";
  EXPECT_EQ(parse_measurements(text, "/a/m.csv").content_hash, parse_measurements(text, "/b/m.csv").content_hash);
  EXPECT_NE(parse_measurements(text, "m.csv").content_hash, parse_measurements(text + "0.55,0,20,0,1\n", "m.csv").content_hash);
}

TEST(MeasurementFile, NonPositiveRowsAreLeftOutAndListed) {
  const MeasurementFile m = parse_measurements(kHeader + "0.55,0,10,0,1\n0.55,0,20,0,0\n0.55,0,30,0,-0.002\n", "m.csv");
  ASSERT_EQ(m.rows.size(), 1u);
  ASSERT_EQ(m.left_out.size(), 2u);
  EXPECT_EQ(m.left_out[0].line, 3);
  EXPECT_EQ(m.left_out[1].line, 4);
  EXPECT_NE(refusal(kHeader + "0.55,0,10,0,0\n").find("no row with a positive BRDF"), std::string::npos);
}

TEST(MeasurementFile, RefusalsNameLineColumnAndColumnName) {
  EXPECT_EQ(refusal("wavelength,theta_i,theta_r,phi,brdf\n").rfind("m.csv:1:1: header: expected the header", 0), 0u);
  EXPECT_EQ(refusal(kHeader + "0.55,0,10,0,nan\n"), "m.csv:2:13: brdf: expected a finite decimal number, got 'nan'");
  EXPECT_EQ(refusal(kHeader + "0.55,0,1O,0,1\n"), "m.csv:2:8: theta_r: expected a finite decimal number, got '1O'");
  EXPECT_EQ(refusal(kHeader + "0.55,0,10,0\n").rfind("m.csv:2:12: row: expected 5 fields (4 given)", 0), 0u);
  EXPECT_EQ(refusal(kHeader + "0.55,0,10,0,1,2\n").rfind("m.csv:2:15: row: expected 5 fields (6 given)", 0), 0u);
  EXPECT_EQ(refusal(kHeader + "0.55,0,95,0,1\n").rfind("m.csv:2:8: theta_r: must lie in [-90, 90] deg", 0), 0u);
  EXPECT_EQ(refusal(kHeader + "0,0,10,0,1\n"), "m.csv:2:1: wavelength_um: must be > 0 um");
  EXPECT_EQ(refusal(kHeader + "0.55,0,10,0,1,\n").rfind("m.csv:2:15: row:", 0), 0u);
  EXPECT_EQ(refusal("wavelength_um,theta_i,theta_r,phi,brdf,sigma\n0.55,0,10,0,1,0\n"), "m.csv:2:15: sigma: must be > 0");
  EXPECT_EQ(refusal("wavelength_um,theta_i,theta_r,phi,brdf,sigma,weight\n").rfind("m.csv:1:1: header:", 0), 0u);
  EXPECT_EQ(refusal(""), "m.csv: header: empty file: no header line");
  EXPECT_EQ(refusal(kHeader + "0.55,0,10,0,1e999\n"), "m.csv:2:13: brdf: expected a finite decimal number, got '1e999'");
}

TEST(MeasurementFile, DhrFileIsReadAndCheckedTheSameWay) {
  const DhrFile d = parse_dhr("wavelength_um,dhr,incidence_deg\n0.45,0.2,8\n0.55,0.3,8\n", "d.csv");
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.incidence_deg, 8.0);
  EXPECT_FALSE(parse_dhr("wavelength_um,dhr\n0.5,0.2\n", "d.csv").incidence_deg.has_value());
  EXPECT_EQ(dhr_refusal("wavelength_um,dhr\n0.5,1.2\n"), "d.csv:2:5: dhr: must lie in [0, 1]");
  EXPECT_EQ(dhr_refusal("wavelength_um,dhr\n0.5,0.2\n0.5,0.3\n"), "d.csv:3:1: wavelength_um: wavelengths must increase strictly");
  EXPECT_EQ(dhr_refusal("wavelength_um,dhr,incidence_deg\n0.5,0.2,8\n0.6,0.2,10\n"),
            "d.csv:3:9: incidence_deg: must be the same on every row");
  EXPECT_EQ(dhr_refusal("wavelength_um,dhr\n"), "d.csv: dhr: no DHR row");
}

}  // namespace nefbm
