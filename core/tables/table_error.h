#pragma once
// How well a table reproduces its model: lookup against Material::eval on a
// fixed, seeded set of geometries, both directions cosine-distributed (the
// measure in which a renderer weighs them).

#include <cstdint>

#include "tables/brdf_table.h"

namespace nefbm {

struct TableError {
  double l2_rel = 0.0;   // sqrt(sum (lookup - model)^2 / sum model^2)
  double max_rel = 0.0;  // max |lookup - model| / model over points where model > 0
  // The same over the points with both theta_i and theta_r <= 85 deg: near
  // grazing the first-surface term grows like 1/cos and a handful of points
  // there dominate the full figures.
  double l2_rel_85 = 0.0;
  double max_rel_85 = 0.0;
  int points = 0;
};

TableError measure_table_error(const Material& m, const ReferenceWeights& w, const BrdfTable& t,
                               int points = 20000, uint64_t seed = 1);

// The largest relative error of the table's directional albedo against the
// model's over theta_i = 0, 5, 10, ... up to max_theta_deg (and at
// max_theta_deg itself); what resolution: auto and the sweep report judge.
double max_albedo_error(const Material& m, const ReferenceWeights& w, const BrdfTable& t, double max_theta_deg);

// The share of the table's bihemispherical albedo held by rho_d, from the
// grid values weighted by each cell's projected solid angle (and each row's).
double diffuse_share(const BrdfTable& t);

}  // namespace nefbm
