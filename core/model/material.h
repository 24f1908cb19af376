#pragma once
// A material: its reference wavelengths (eq. 10 each), an optional DHR
// spectrum, and the spectral interpolation of eq. 11 that joins them.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/brdf_terms.h"
#include "model/geometry.h"
#include "model/reference.h"
#include "spectral/channel.h"
#include "spectral/piecewise_linear.h"

namespace nefbm {

// The twelve NEF categories, in the spec's order.
const std::vector<std::string>& nef_categories();

// rho(W) = sum_j c[j] rho(W; lambda_j): every spectral question (one
// wavelength, or a channel's weighted mean) reduces to such weights, so a
// table costs J model evaluations per geometry whatever the spectral sampling.
struct ReferenceWeights {
  std::vector<double> c;
};

struct MaterialInfo {
  std::string id;
  std::string name;
  std::string category;
  std::string file;  // where it was read from, if from a file
  // Keys the spec does not name, kept to be shown: (dotted key, text).
  std::vector<std::pair<std::string, std::string>> extra;
  std::string content_hash = {};  // XXH3-128 of the file's bytes (hex), for cache keys
};

// Bounds the material reader adds to spec section 6 so that every geometry in
// range (angles in degrees below 90, so cos theta >= 2.5e-16) gives a finite
// BRDF, after eq. 11's division by A_j too; configs/materials/README.md derives
// them. Table values of f0, rho_d and rho_v in 1/sr; B and s dimensionless.
struct MaterialBounds {
  static constexpr double max_value = 1e50;  // B, table f0 values, rho_d, rho_v
  static constexpr double min_slope = 1e-25, max_slope = 1e25;  // s: s^2 and 1/s^2 <= 1e50
  static constexpr double min_reference_dhr = 1e-100;  // A_j, when a DHR spectrum is given
};

// Thrown by Material's constructor when a DHR spectrum is given but the model's
// own DHR A_j at some reference is below MaterialBounds::min_reference_dhr (0
// included): dividing by it is not safe (spec section 3).
struct ReferenceDhrTooSmall : std::invalid_argument {
  ReferenceDhrTooSmall(size_t j, double a);
  size_t index;
};

class Material {
 public:
  // dhr: rho_d(lambda), Outside::hold. Computes A_j, the model's DHR at
  // dhr_incidence_deg for each reference (used only when dhr is given).
  Material(MaterialInfo info, std::vector<Reference> references,
           std::optional<PiecewiseLinear> dhr, double dhr_incidence_deg);

  const MaterialInfo& info() const { return info_; }
  const std::string& id() const { return info_.id; }
  const std::vector<Reference>& references() const { return references_; }
  const std::optional<PiecewiseLinear>& dhr() const { return dhr_; }
  double dhr_incidence_deg() const { return dhr_incidence_deg_; }
  // A_j for each reference (dimensionless); see spec section 3.
  const std::vector<double>& reference_dhr() const { return reference_dhr_; }

  // Eq. 11 at one wavelength (micrometres).
  ReferenceWeights weights_at(double lambda_um) const;
  // The channel coefficients C_cj of spec section 4, integrated exactly (the
  // integrand is piecewise cubic; Simpson's rule on each piece between the
  // union of all breakpoints). Throws std::invalid_argument for a channel of
  // zero total weight.
  ReferenceWeights weights_for(const Channel& channel) const;

  // The one evaluation path of the model: per term, 1/sr.
  BrdfTerms eval(const ReferenceWeights& w, const BrdfGeometry& g) const;
  // Directional albedo per term (dimensionless) at incidence theta_i.
  BrdfTerms albedo(const ReferenceWeights& w, Degrees theta_i) const;

 private:
  MaterialInfo info_;
  std::vector<Reference> references_;
  std::optional<PiecewiseLinear> dhr_;
  double dhr_incidence_deg_;
  std::vector<double> reference_dhr_;
};

}  // namespace nefbm
