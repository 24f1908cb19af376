#pragma once
// Fitting one reference wavelength of eq. 10 to measured BRDF rows (nefbm fit,
// docs/model.md section 7): rows classified, parameters seeded from closed
// forms, then refined jointly by robust nonlinear least squares on log BRDF
// (Ceres Solver, included only by reference_fit.cpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "measurement_file.h"
#include "model/first_surface.h"
#include "model/reference.h"

namespace nefbm {

enum class RowClass { near_zero_bistatic, specular, other };
const char* row_class_name(RowClass c);

// Near-zero-bistatic: bistatic angle 2 beta at most 10 deg (the protocol's is
// 6 deg). Specular: otherwise, with the receiver within 5 deg of the source's
// mirror direction. Everything else is `other`.
struct RowClassThresholds {
  static constexpr double max_bistatic_deg = 10.0;
  static constexpr double max_mirror_offset_deg = 5.0;
};
RowClass classify_row(const SignedGeometry& g);

// The parameters `--fix` may hold: n, k, rho_d, rho_v, tau, omega, and B, s
// for a parametric f0.
const std::vector<std::string>& fit_parameter_names();

struct ReferenceFitOptions {
  FirstSurface::Form form = FirstSurface::Form::table;
  std::map<std::string, double> fixed;  // name -> value held
  // name -> [lo, hi]: a range the parameter is kept in (within the reader's
  // bounds), e.g. tau and Omega within the catalog's.
  std::map<std::string, std::pair<double, double>> ranges;
  // eq. 11: constrain the model's DHR A_j at this incidence to the target.
  std::optional<double> dhr_target;
  double dhr_incidence_deg = 10.0;
};

struct FittedParameter {
  std::string name;
  double value = 0;
  bool fixed = false;
  double stderr_ = 0;  // from the solver's covariance; +inf where the rows do not determine it
};

struct ReferenceFit {
  ReferenceParams params;
  std::vector<FittedParameter> parameters;  // every parameter, f0 nodes as "f0@<deg>"
  std::map<RowClass, int> rows_per_class;
  std::vector<std::string> warnings;        // each a sentence naming the parameter
  std::vector<double> table_nodes_deg;      // table form: where the nodes were placed
  int iterations = 0;
  // With a DHR target: the model's DHR fitted to the rows alone, and after the
  // constraint; their log ratio to the target is the tension reported.
  std::optional<double> dhr_free, dhr_constrained;
  double rms_log_free = 0;  // in-plane RMS of log(model/measured) before the DHR constraint
};

// `rows` all at wavelength_um. An InputError (field "rows") when they are too
// few for the free parameters, naming what is missing; `where` names the file.
ReferenceFit fit_reference(const std::vector<MeasurementRow>& rows, double wavelength_um,
                           const ReferenceFitOptions& options, const std::string& where);

}  // namespace nefbm
