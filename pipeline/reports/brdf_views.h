#pragma once
// The BRDF pictures of Westlund and Meyer's Figs. 6 and 7, for one material
// and one channel: in-plane curves against signed theta_r, their lobes in
// polar form, and the whole reflected hemisphere at theta_i = 60 deg.
//
// Signed theta_r in the plane of incidence (spec section 1, phi = 180 deg):
// theta_r > 0 lies on the forward side (dphi = 180 deg), where the mirror
// direction is theta_r = +theta_i; theta_r < 0 on the source side (dphi = 0),
// where -theta_i is retroreflection.

#include <string>
#include <vector>

#include "model/brdf_terms.h"

namespace nefbm {

class BrdfTable;
class Material;
struct Channel;
struct ReferenceWeights;

// The incidence angles of the in-plane and lobe pictures, deg.
inline constexpr double kViewIncidences[] = {0, 30, 60, 75, 85};

// Signed theta_r, ascending: the multiples of step_deg within [-89.9, 89.9]
// deg (as the doubles nearest the decimals, so 0.1 steps hold 30 exactly),
// with +-theta_i added where they are not among them.
std::vector<double> in_plane_angles(double theta_i_deg, double step_deg);

struct InPlaneCurve {
  double theta_i_deg = 0.0;
  std::vector<double> theta_r_deg;  // signed, as above
  std::vector<BrdfTerms> model;     // eq. 10-11 per term, 1/sr
  std::vector<double> table;        // the table's lookup at the same angles, 1/sr; empty without a table
};

// The model (and the channel's table, if not null) along the plane of incidence.
InPlaneCurve in_plane_curve(const Material& m, const ReferenceWeights& w, double theta_i_deg,
                            const std::vector<double>& theta_r_deg, const BrdfTable* table);

// The BRDF (1/sr) over the reflected hemisphere on a size x size grid, row 0
// at the top, in the Lambert equal-area projection: the disc's centre is the
// normal, its rim the horizon, radius sqrt(2) sin(theta_r / 2); the source
// side (dphi = 0) to the left, the forward side (dphi = 180 deg) to the right.
// Cells whose centre lies outside the disc hold NaN (no data).
std::vector<double> hemisphere_brdf(const Material& m, const ReferenceWeights& w, double theta_i_deg, int size);

struct BrdfFigure {
  std::string file;     // relative to the report's folder
  std::string caption;  // says what is plotted, in which units
};

// Writes, into dir (created if missing), for the channel `ch` of material m
// (material_id names the files and titles):
//   brdf_<id>_<ch>_in_plane.svg, brdf_<id>_<ch>_lobes.svg, brdf_<id>_<ch>_hemisphere_60.png.
// `table`, if not null, must be that channel's table; its lookups join the
// in-plane picture. Returns the figures in that order.
std::vector<BrdfFigure> write_brdf_views(const std::string& dir, const Material& m, const std::string& material_id,
                                         const Channel& ch, const BrdfTable* table);

}  // namespace nefbm
