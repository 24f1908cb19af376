#include "reports/dhr_spectrum.h"

#include <regex>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "model/material.h"
#include "support/make_reference.h"
#include "support/svg_checks.h"

namespace nefbm {

namespace {

// The circles drawn in one palette colour.
int markers(const std::string& svg, const std::string& colour) {
  return test::count(svg, "r=\"2.4\" fill=\"" + colour + "\"/>");
}

// Each band's rectangle: its x and width in px, in the order drawn.
std::vector<std::pair<double, double>> bands(const std::string& svg) {
  std::vector<std::pair<double, double>> out;
  const std::regex re("<rect class=\"band\" x=\"([^\"]+)\" y=\"[^\"]+\" width=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
  return out;
}

}  // namespace

// Red Dirt, as the paper's Fig. 3: the spectrum, the three channels' bands side
// by side (B, G, R from left to right), a point at each reference wavelength
// on the spectrum and one for the model's own DHR there.
TEST(DhrSpectrum, RedDirtShowsItsSpectrumBandsAndReferencePoints) {
  const Material m =
      load_material_file(std::string(NEFBM_SOURCE_DIR) + "/configs/materials/0221-red-dirt.yaml").material;
  ASSERT_TRUE(m.dhr());
  const size_t refs = m.references().size();
  ASSERT_GE(refs, 2u);
  const std::string svg = svg_plot(dhr_spectrum_plot(m, "0221", default_channels()));
  test::expect_clean(svg);
  EXPECT_NE(svg.find("0221 Red Dirt: DHR spectrum"), std::string::npos);
  EXPECT_EQ(markers(svg, "#CC79A7"), static_cast<int>(refs) + 1);  // on the spectrum, and the legend's key
  EXPECT_EQ(markers(svg, "#E69F00"), static_cast<int>(refs) + 1);  // A_j
  EXPECT_NE(svg.find("<path d=\"M"), std::string::npos);          // the spectrum's line
  const auto b = bands(svg);
  ASSERT_EQ(b.size(), 3u);  // R, G, B in default_channels() order
  EXPECT_GT(b[0].first, b[1].first);
  EXPECT_GT(b[1].first, b[2].first);
  for (const auto& [x, w] : b) EXPECT_GT(w, 20.0);
  for (const char* name : {">R</text>", ">G</text>", ">B</text>"}) EXPECT_NE(svg.find(name), std::string::npos) << name;
}

TEST(DhrSpectrum, AMaterialWithoutASpectrumSaysSoAndStillShowsItsReferences) {
  const Material m = test::material({test::reference(FirstSurface::gaussian(0.5, 0.3))});
  ASSERT_FALSE(m.dhr());
  const std::string svg = svg_plot(dhr_spectrum_plot(m, "t", default_channels()));
  test::expect_clean(svg);
  EXPECT_NE(svg.find("t test: no DHR spectrum"), std::string::npos);
  EXPECT_NE(svg.find(">no DHR spectrum given</text>"), std::string::npos);
  EXPECT_EQ(markers(svg, "#CC79A7"), 0);
  EXPECT_EQ(markers(svg, "#E69F00"), 2);  // A_j at the one reference, and the legend's key
  EXPECT_EQ(svg.find("<path d=\"M"), std::string::npos);
  EXPECT_EQ(bands(svg).size(), 3u);
}

}  // namespace nefbm
