#include "io/material_file.h"
#include "util/error.h"

#include <gtest/gtest.h>

namespace nefbm {

namespace {

// Line numbers below refer to this text.
const std::string kValid = R"(id: "0221"
name: Red Dirt
category: soil
dhr_incidence_deg: 10
dhr:
  - [0.40, 0.06]
  - [0.70, 0.31]
reference:
  - wavelength_um: 0.45
    n: 1.55
    k: 0.0
    first_surface:
      cauchy: {B: 0.05, s: 0.35}
    rho_d: 0.08
    rho_v: 0.01
    tau_deg: 20
    omega_deg: 40
  - wavelength_um: 0.65
    n: 1.56
    k: 0.001
    first_surface:
      table: [[0, 2.1], [5, 1.4], [10, 0.5], [20, 0.05], [90, 0.001]]
    rho_d: 0.1
    rho_v: 0.01
    tau_deg: 20
    omega_deg: 40
source: handbook
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

struct Refusal {
  const char* what;
  std::string text;
  std::string field;  // expected InputError::field()
  int line;           // expected line
};

// Each case refused at its field and line of m.yaml, the message naming both.
void expect_refused(const std::vector<Refusal>& cases) {
  for (const Refusal& c : cases) {
    try {
      parse_material(c.text, "m.yaml");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), c.field) << c.what << ": " << e.what();
      EXPECT_EQ(e.location().line, c.line) << c.what << ": " << e.what();
      EXPECT_EQ(e.location().file, "m.yaml") << c.what;
      EXPECT_NE(std::string(e.what()).find("m.yaml:"), std::string::npos) << e.what();
    }
  }
}

}  // namespace

TEST(MaterialFile, ValidFileLoads) {
  const LoadedMaterial m = parse_material(kValid, "red.yaml");
  EXPECT_EQ(m.material.id(), "0221");
  EXPECT_EQ(m.material.info().category, "soil");
  ASSERT_EQ(m.material.references().size(), 2u);
  EXPECT_EQ(m.material.references()[1].params().first_surface.form(), FirstSurface::Form::table);
  ASSERT_EQ(m.material.info().extra.size(), 1u);
  EXPECT_EQ(m.material.info().extra[0].first, "source");
  EXPECT_TRUE(m.warnings.empty());
}

TEST(MaterialFile, DefaultDhrIncidenceIsTen) {
  const LoadedMaterial m = parse_material(replace(kValid, "dhr_incidence_deg: 10\n", ""), "x.yaml");
  EXPECT_EQ(m.material.dhr_incidence_deg(), 10.0);
}

TEST(MaterialFile, EveryRuleIsRefusedWithFieldAndLine) {
  const std::vector<Refusal> cases{
      {"missing id", replace(kValid, "id: \"0221\"\n", ""), "id", 1},
      {"missing name", replace(kValid, "name: Red Dirt\n", ""), "name", 1},
      {"missing category", replace(kValid, "category: soil\n", ""), "category", 1},
      {"missing reference", kValid.substr(0, kValid.find("reference:")), "reference", 1},
      {"empty reference", replace(kValid, kValid.substr(kValid.find("reference:"), kValid.find("source:") - kValid.find("reference:")), "reference: []\n"), "reference", 8},
      {"missing n", replace(kValid, "    n: 1.55\n", ""), "reference[0].n", 9},
      {"missing k", replace(kValid, "    k: 0.0\n", ""), "reference[0].k", 9},
      {"missing rho_d", replace(kValid, "    rho_d: 0.08\n", ""), "reference[0].rho_d", 9},
      {"missing rho_v", replace(kValid, "    rho_v: 0.01\n    tau_deg: 20\n    omega_deg: 40\n  - wave", "    tau_deg: 20\n    omega_deg: 40\n  - wave"), "reference[0].rho_v", 9},
      {"missing tau_deg", replace(kValid, "    tau_deg: 20\n    omega_deg: 40\n  -", "    omega_deg: 40\n  -"), "reference[0].tau_deg", 9},
      {"missing omega_deg", replace(kValid, "    omega_deg: 40\n  -", "  -"), "reference[0].omega_deg", 9},
      {"missing wavelength", replace(kValid, "  - wavelength_um: 0.45\n    n", "  - n"), "reference[0].wavelength_um", 9},
      {"missing first_surface", replace(kValid, "    first_surface:\n      cauchy: {B: 0.05, s: 0.35}\n", ""), "reference[0].first_surface", 9},
      {"wrong type n", replace(kValid, "n: 1.55", "n: high"), "reference[0].n", 10},
      {"quoted number", replace(kValid, "n: 1.55", "n: \"1.55\""), "reference[0].n", 10},
      {"wrong type reference", replace(kValid, "  - wavelength_um: 0.45\n", "  - wavelength_um: [0.45]\n"), "reference[0].wavelength_um", 9},
      {"not a map", "- 1\n- 2\n", "", 1},
      {"numeric id", replace(kValid, "id: \"0221\"", "id: 0221"), "id", 1},
      {"unknown category", replace(kValid, "category: soil", "category: sand"), "category", 3},
      {"missing form", replace(kValid, "      cauchy: {B: 0.05, s: 0.35}\n", "      {}\n"), "reference[0].first_surface", 13},
      {"unknown form", replace(kValid, "cauchy: {B: 0.05", "lorentz: {B: 0.05"), "reference[0].first_surface.lorentz", 13},
      {"two forms", replace(kValid, "      cauchy: {B: 0.05, s: 0.35}\n", "      cauchy: {B: 0.05, s: 0.35}\n      gaussian: {B: 0.05, s: 0.2}\n"), "reference[0].first_surface", 14},
      {"negative rho_d", replace(kValid, "rho_d: 0.08", "rho_d: -0.08"), "reference[0].rho_d", 14},
      {"negative rho_v", replace(kValid, "rho_v: 0.01\n    tau_deg: 20\n    omega_deg: 40\n  -", "rho_v: -0.01\n    tau_deg: 20\n    omega_deg: 40\n  -"), "reference[0].rho_v", 15},
      {"negative table value", replace(kValid, "[20, 0.05]", "[20, -0.05]"), "reference[1].first_surface.table[3][1]", 22},
      {"negative dhr", replace(kValid, "[0.40, 0.06]", "[0.40, -0.06]"), "dhr[0][1]", 6},
      {"dhr above 1", replace(kValid, "[0.70, 0.31]", "[0.70, 1.31]"), "dhr[1][1]", 7},
      {"s zero", replace(kValid, "s: 0.35", "s: 0"), "reference[0].first_surface.cauchy.s", 13},
      {"s negative", replace(kValid, "s: 0.35", "s: -0.1"), "reference[0].first_surface.cauchy.s", 13},
      {"B zero", replace(kValid, "B: 0.05", "B: 0"), "reference[0].first_surface.cauchy.B", 13},
      {"n zero", replace(kValid, "n: 1.55", "n: 0"), "reference[0].n", 10},
      {"n negative", replace(kValid, "n: 1.55", "n: -1.5"), "reference[0].n", 10},
      {"k negative", replace(kValid, "k: 0.0", "k: -0.1"), "reference[0].k", 11},
      {"tau negative", replace(kValid, "tau_deg: 20\n    omega_deg: 40\n  -", "tau_deg: -1\n    omega_deg: 40\n  -"), "reference[0].tau_deg", 16},
      {"omega negative", replace(kValid, "omega_deg: 40\n  -", "omega_deg: -4\n  -"), "reference[0].omega_deg", 17},
      {"wavelengths out of order", replace(kValid, "wavelength_um: 0.65", "wavelength_um: 0.45"), "reference[1].wavelength_um", 18},
      {"dhr out of order", replace(kValid, "[0.70, 0.31]", "[0.30, 0.31]"), "dhr[1][0]", 7},
      {"table angle above 90", replace(kValid, "[90, 0.001]", "[91, 0.001]"), "reference[1].first_surface.table[4][0]", 22},
      {"table angle negative", replace(kValid, "[[0, 2.1]", "[[-1, 2.1]"), "reference[1].first_surface.table[0][0]", 22},
      {"table out of order", replace(kValid, "[10, 0.5]", "[4, 0.5]"), "reference[1].first_surface.table[2][0]", 22},
      {"dhr incidence 90", replace(kValid, "dhr_incidence_deg: 10", "dhr_incidence_deg: 90"), "dhr_incidence_deg", 4},
      {"not finite", replace(kValid, "n: 1.55", "n: .inf"), "reference[0].n", 10},
      {"duplicate key", replace(kValid, "    n: 1.55\n", "    n: 1.55\n    n: 1.6\n"), "reference[0].n", 11},
      {"yaml syntax", replace(kValid, "cauchy: {B: 0.05, s: 0.35}", "cauchy: {B: 0.05, s: 0.35"), "", 14},
      {"dhr pair", replace(kValid, "[0.40, 0.06]", "[0.40, 0.06, 1]"), "dhr[0]", 6},
  };
  expect_refused(cases);
}

TEST(MaterialFile, ZeroModelDhrWithSpectrumIsRefusedAtItsReference) {
  const std::string t = replace(replace(kValid, "cauchy: {B: 0.05, s: 0.35}", "table: [[0, 0]]"),
                                "rho_d: 0.08\n    rho_v: 0.01", "rho_d: 0\n    rho_v: 0");
  try {
    parse_material(t, "m.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reference[0]");
    EXPECT_EQ(e.location().line, 9);
  }
}

// Beyond spec section 6 (MaterialBounds, configs/materials/README.md): no
// denormal number, and magnitudes that keep every BRDF value finite.
TEST(MaterialFile, DenormalsAndUnboundedMagnitudesAreRefusedAtTheField) {
  const std::vector<Refusal> cases{
      {"denormal B", replace(kValid, "B: 0.05", "B: 1e-310"), "reference[0].first_surface.cauchy.B", 13},
      {"denormal k", replace(kValid, "k: 0.0", "k: 5e-324"), "reference[0].k", 11},
      {"denormal table value", replace(kValid, "[90, 0.001]", "[90, 1e-320]"), "reference[1].first_surface.table[4][1]", 22},
      {"denormal dhr", replace(kValid, "[0.40, 0.06]", "[0.40, 1e-309]"), "dhr[0][1]", 6},
      {"denormal tau", replace(kValid, "tau_deg: 20\n    omega_deg: 40\n  -", "tau_deg: 1e-310\n    omega_deg: 40\n  -"), "reference[0].tau_deg", 16},
      {"B huge", replace(kValid, "B: 0.05", "B: 1e300"), "reference[0].first_surface.cauchy.B", 13},
      {"B above the bound", replace(kValid, "B: 0.05", "B: 1.000000000000001e50"), "reference[0].first_surface.cauchy.B", 13},
      {"s tiny", replace(kValid, "s: 0.35", "s: 1e-300"), "reference[0].first_surface.cauchy.s", 13},
      {"s below the bound", replace(kValid, "s: 0.35", "s: 9.9e-26"), "reference[0].first_surface.cauchy.s", 13},
      {"s huge", replace(kValid, "s: 0.35", "s: 1e300"), "reference[0].first_surface.cauchy.s", 13},
      {"table value huge", replace(kValid, "[5, 1.4]", "[5, 1e300]"), "reference[1].first_surface.table[1][1]", 22},
      {"rho_d huge", replace(kValid, "rho_d: 0.08", "rho_d: 1e51"), "reference[0].rho_d", 14},
      {"rho_v huge", replace(kValid, "rho_v: 0.01\n    tau_deg: 20\n    omega_deg: 40\n  -", "rho_v: 1e51\n    tau_deg: 20\n    omega_deg: 40\n  -"), "reference[0].rho_v", 15},
  };
  expect_refused(cases);
}

TEST(MaterialFile, MagnitudesAtTheBoundsLoad) {
  std::string t = replace(kValid, "cauchy: {B: 0.05, s: 0.35}", "gaussian: {B: 1e50, s: 1e-25}");
  t = replace(t, "[[0, 2.1]", "[[0, 1e50]");
  t = replace(t, "rho_d: 0.08", "rho_d: 1e50");
  t = replace(t, "rho_v: 0.01", "rho_v: 1e50");
  t = replace(t, "k: 0.0", "k: 2.2250738585072014e-308");  // the smallest normal double
  const LoadedMaterial m = parse_material(t, "m.yaml");
  EXPECT_EQ(m.material.references()[0].params().first_surface.b(), 1e50);
  EXPECT_EQ(m.material.references()[0].params().first_surface.s(), 1e-25);
  const LoadedMaterial wide = parse_material(replace(kValid, "s: 0.35", "s: 1e25"), "m.yaml");
  EXPECT_EQ(wide.material.references()[0].params().first_surface.s(), 1e25);
}

// A denormal B passed as > 0 and made a denormal A_j, and eq. 11 divided by
// it (NaN); a normal but tiny B makes an A_j that is no safer to divide by.
TEST(MaterialFile, ModelDhrTooSmallToDivideByIsRefusedAtItsReference) {
  const std::string t = replace(replace(kValid, "B: 0.05", "B: 1e-200"),
                                "rho_d: 0.08\n    rho_v: 0.01", "rho_d: 0\n    rho_v: 0");
  try {
    parse_material(t, "m.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reference[0]");
    EXPECT_EQ(e.location().line, 9);
    EXPECT_NE(std::string(e.what()).find("below 1e-100"), std::string::npos) << e.what();
  }
}

TEST(MaterialFile, MisspeltKeysWarnButAreKept) {
  std::string t = replace(kValid, "    omega_deg: 40\n  -", "    omega_deg: 40\n    tau: 20\n  -");
  t = replace(t, "    rho_d: 0.1\n", "    rho_d: 0.1\n    rho_D: 0.1\n");
  t += "Category: x\nnotes: anything\n";
  const LoadedMaterial m = parse_material(t, "m.yaml");
  ASSERT_EQ(m.warnings.size(), 3u);
  EXPECT_NE(m.warnings[0].find("did you mean 'category'"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[1].find("m.yaml:18:5: reference[0].tau: warning"), std::string::npos) << m.warnings[1];
  EXPECT_NE(m.warnings[1].find("did you mean 'tau_deg'"), std::string::npos) << m.warnings[1];
  EXPECT_NE(m.warnings[2].find("did you mean 'rho_d'"), std::string::npos) << m.warnings[2];
  // Kept and shown: source, Category, notes, tau, rho_D.
  EXPECT_EQ(m.material.info().extra.size(), 5u);
}

TEST(MaterialFile, MissingFileNamesIt) {
  try {
    load_material_file("/nonexistent/x.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, "/nonexistent/x.yaml");
  }
}

}  // namespace nefbm
