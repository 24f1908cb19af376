#pragma once
// What a material's albedo figures at 80-89.9 deg are, for the energy and
// stability reports: the model's own grazing gain (its albedo's growth from
// normal incidence, and where it passes 1: eq. 10's 1/cos theta_i, spec
// section 5) and, on top of it, the table's error (its albedo against the
// model's).

#include <string>
#include <vector>

#include "model/material.h"
#include "tables/brdf_table.h"

namespace nefbm {

// Albedos at one incidence angle theta (deg), dimensionless: the model's
// total and first-surface term, and the table's (table_albedo).
struct GrazingPoint {
  double theta, albedo, first_surface, table;
  double table_error() const { return table / albedo - 1.0; }
};

// The angles the stability report gives, deg.
const std::vector<double>& grazing_angles();

// The points at 0 deg and at each of grazing_angles(), in that order.
std::vector<GrazingPoint> grazing_points(const Material& m, const ReferenceWeights& w, const BrdfTable& t);

// One sentence for one angle: the model's albedo there and its ratio to
// normal incidence (the model's gain, with "above 1" where it is), and the
// table's error on top of it.
std::string grazing_point_sentence(const GrazingPoint& normal, const GrazingPoint& p, const std::string& resolution);

// The whole of 80-89.9 deg in two sentences, for a channel: the model's rise
// (its albedo and first-surface term at 80 and 89.9 deg against normal
// incidence) and the table's error at 80, 85 and 89.9 deg, named as table
// error, small or not by `tolerance`. points holds 0, 80, 85 and 89.9 deg.
std::string grazing_explanation(const std::vector<GrazingPoint>& points, const std::string& channel,
                                const std::string& resolution, double tolerance);

}  // namespace nefbm
