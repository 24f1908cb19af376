#pragma once
// The measurement files `nefbm fit` reads: measured BRDF rows and an optional
// DHR spectrum, as strict numeric CSV (docs/model.md section 7).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/geometry.h"

namespace nefbm {

// One measured value: a signed geometry (spec section 1, degrees) and the
// unpolarized BRDF in 1/sr. sigma (1/sr, the row's standard error) and weight
// (relative) are optional columns; absent, sigma is 0 and weight 1.
struct MeasurementRow {
  int line = 0;  // 1-based line in the file
  double wavelength_um = 0;
  double theta_i = 0, theta_r = 0, phi = 0;
  double brdf = 0;
  double sigma = 0;
  double weight = 1;
  // The optional other_model column: another model's value for the row
  // (1/sr; a published fit, say), not fitted, carried into the report
  // beside ours. NaN when absent.
  double other_model = std::numeric_limits<double>::quiet_NaN();
};

struct MeasurementFile {
  std::string base_name;     // the file's name without its folder
  std::string content_hash;  // XXH3-128 of its bytes (hex)
  std::vector<MeasurementRow> rows;      // brdf > 0: the rows the log fit uses
  std::vector<MeasurementRow> left_out;  // brdf <= 0 (after dark subtraction): listed, not fitted
};

struct DhrSample {
  double wavelength_um, dhr;
};

struct DhrFile {
  std::string base_name, content_hash;
  std::vector<DhrSample> samples;           // wavelengths strictly increasing, dhr in [0, 1]
  std::optional<double> incidence_deg;      // the optional incidence_deg column, equal on every row
};

// Header `wavelength_um,theta_i,theta_r,phi,brdf`, then optionally `sigma` or
// `weight` (not both), then optionally `other_model`, in that order; one row a line, fields separated by a
// comma (blanks around a field allowed), blank lines and lines starting with
// '#' skipped. Every field must be a finite decimal number: wavelength > 0,
// polar angles in [-90, 90], sigma > 0, weight > 0, other_model > 0. Anything else is an
// InputError at file:line:column naming the column.
MeasurementFile parse_measurements(const std::string& text, const std::string& path);
MeasurementFile read_measurements(const std::string& path);

// Header `wavelength_um,dhr` and optionally `incidence_deg`.
DhrFile parse_dhr(const std::string& text, const std::string& path);
DhrFile read_dhr(const std::string& path);

}  // namespace nefbm
