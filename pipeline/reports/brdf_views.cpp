#include "reports/brdf_views.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/material.h"
#include "reports/heat_map.h"
#include "reports/polar_plot.h"
#include "reports/xy_plot.h"
#include "tables/brdf_table.h"

namespace nefbm {

namespace {

constexpr double kHemisphereIncidence = 60.0;  // deg
constexpr int kHemisphereSize = 321;           // grid cells a side
constexpr double kRangeTheta = 80.0;           // deg: the hemisphere's colour range is taken inside it
constexpr double kPlaneDecades = 6.0;          // in-plane curves: the floor stays in view under a grazing peak
constexpr double kLobeDecades = 4.0;           // lobe radius and hemisphere colours

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// A file-name-safe form of an id or channel name.
std::string file_part(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  return out.empty() ? "_" : out;
}

std::string incidences_text() {
  std::string s;
  for (double t : kViewIncidences) s += (s.empty() ? "" : ", ") + num(t);
  return s + " deg";
}

// The decade-aligned [lo, hi] holding `top` with at most `decades` below it,
// raised to the data's own minimum when that is higher.
std::pair<double, double> log_window(double bottom, double top, double decades) {
  const double hi = std::pow(10.0, std::ceil(std::log10(top) - 1e-9));
  const double lo = std::pow(10.0, std::floor(std::log10(std::max(bottom, top * std::pow(10.0, -decades))) + 1e-9));
  return {lo, hi > lo ? hi : lo * 10};
}

struct Extremes {
  double min_positive = std::numeric_limits<double>::infinity();
  double max = 0.0;
  void add(double v) {
    if (std::isfinite(v) && v > 0) min_positive = std::min(min_positive, v), max = std::max(max, v);
  }
  bool any() const { return max > 0; }
};

// model: the curves for kViewIncidences; lookups: the table's (empty without one).
BrdfFigure in_plane_figure(const std::string& dir, const std::string& file, const std::string& who,
                           const std::vector<InPlaneCurve>& model, const std::vector<InPlaneCurve>& lookups,
                           const BrdfTable* table) {
  Plot p;
  p.title = who + ": BRDF in the plane of incidence";
  p.x = {"theta_r (deg), signed: < 0 source side, > 0 forward side", Scale::linear, std::pair{-90.0, 90.0}, 30.0};
  p.y.label = "BRDF (1/sr)";
  p.y.scale = Scale::log10;
  Extremes e;
  double rho_d = 0.0;
  for (size_t k = 0; k < model.size(); ++k) {
    const InPlaneCurve& c = model[k];
    const int colour = static_cast<int>(k);
    Series total{"theta_i = " + num(c.theta_i_deg) + " deg", c.theta_r_deg, {}, Marks::line, Dash::solid, colour, {}, {}};
    Series floor{"", c.theta_r_deg, {}, Marks::line, Dash::dotted, colour, {}, {}};
    for (const BrdfTerms& t : c.model) {
      total.y.push_back(t.total());
      floor.y.push_back(t.diffuse + t.volumetric);
      e.add(t.total());
      e.add(t.diffuse + t.volumetric);
      rho_d = std::max(rho_d, t.diffuse);
    }
    p.series.push_back(std::move(total));
    p.series.push_back(std::move(floor));
    if (k < lookups.size())
      p.series.push_back({"", lookups[k].theta_r_deg, lookups[k].table, Marks::points, Dash::solid, colour, {}, {}});
  }
  // Legend keys for the styles, in black.
  p.series.push_back({"diffuse + volumetric terms", {}, {}, Marks::line, Dash::dotted, kBlack, {}, {}});
  if (table)
    p.series.push_back({"table lookup " + table->resolution().str(), {}, {}, Marks::points, Dash::solid, kBlack, {}, {}});
  if (rho_d > 0) p.references.push_back(ReferenceLine::at_y(rho_d, "rho_D = " + num(rho_d) + " 1/sr"));
  if (e.any()) p.y.range = log_window(e.min_positive, e.max, kPlaneDecades);
  write_svg_plot(dir + "/" + file, p);
  std::string caption = "In-plane BRDF (1/sr, log scale) of " + who + " against signed theta_r (deg), for theta_i = " +
                        incidences_text() +
                        ". theta_r > 0: forward side (dphi = 180 deg), mirror direction at theta_r = +theta_i; "
                        "theta_r < 0: source side (dphi = 0), retroreflection at -theta_i. Solid: the model (eq. 10-11); "
                        "dotted: its diffuse + volumetric terms; dashed grey: rho_D.";
  if (table) caption += " Points: the " + table->resolution().str() + " table's lookup every 2 deg.";
  return {file, caption};
}

BrdfFigure lobe_figure(const std::string& dir, const std::string& file, const std::string& who,
                       const std::vector<InPlaneCurve>& model) {
  PolarPlot p;
  p.title = who + ": lobes, BRDF x cos theta_r";
  Extremes e;
  for (size_t k = 0; k < model.size(); ++k) {
    const InPlaneCurve& c = model[k];
    Series s{"theta_i = " + num(c.theta_i_deg) + " deg", c.theta_r_deg, {}, Marks::line, Dash::solid, static_cast<int>(k), {}, {}};
    for (size_t i = 0; i < c.model.size(); ++i) {
      s.y.push_back(c.model[i].total() * cos_deg(std::fabs(c.theta_r_deg[i])));
      e.add(s.y.back());
    }
    p.series.push_back(std::move(s));
    p.rays.push_back({-c.theta_i_deg, static_cast<int>(k)});
  }
  // Linear when the curves span less than a decade, else log10 below the peak.
  const bool log_radius = e.any() && e.max > 10 * e.min_positive;
  std::string scale_text = "radius linear from 0";
  if (log_radius) {
    p.radius_scale = Scale::log10;
    p.radius_range = log_window(e.min_positive, e.max, kLobeDecades);
    scale_text = "radius log10 from " + num(p.radius_range->first) + " at the centre to " +
                 num(p.radius_range->second) + " on the rim";
    if (e.min_positive < p.radius_range->first) scale_text += "; smaller values are drawn at the centre";
  }
  p.radius_label = std::string("BRDF x cos theta_r (1/sr), ") + (log_radius ? "log scale" : "linear scale");
  write_svg_plot(dir + "/" + file, p);
  return {file, "Lobes of " + who + ": BRDF x cos theta_r (1/sr; " + scale_text +
                    ") in the plane of incidence against the reflected angle from the normal (deg; right: forward "
                    "side, dphi = 180 deg; left: source side, dphi = 0), for theta_i = " +
                    incidences_text() + ". Dashed spokes point toward each source."};
}

BrdfFigure hemisphere_figure(const std::string& dir, const std::string& file, const std::string& who,
                             const Material& m, const ReferenceWeights& w) {
  HeatMap h;
  h.title = who + ": BRDF, theta_i = " + num(kHemisphereIncidence) + " deg";
  h.value_label = "BRDF (1/sr), log scale";
  h.columns = h.rows = kHemisphereSize;
  h.values = hemisphere_brdf(m, w, kHemisphereIncidence, kHemisphereSize);
  h.scale = Scale::log10;
  h.disc = true;
  // The colours span the directions up to kRangeTheta: nearer the horizon the
  // first-surface term's 1/cos theta_r would take the whole scale.
  const double rim = std::sqrt(2.0) * sin_deg(kRangeTheta / 2);
  Extremes e;
  for (size_t i = 0; i < h.values.size(); ++i) {
    const double x = 2.0 * (i % kHemisphereSize + 0.5) / kHemisphereSize - 1.0;
    const double y = 1.0 - 2.0 * (i / kHemisphereSize + 0.5) / kHemisphereSize;
    if (std::hypot(x, y) <= rim) e.add(h.values[i]);
  }
  std::string range_text;
  if (e.any()) {
    h.range = std::pair{std::max(e.min_positive, e.max * std::pow(10.0, -kLobeDecades)), e.max};
    range_text = " from " + num(h.range->first) + " to " + num(h.range->second) + " 1/sr, the extremes over theta_r <= " +
                 num(kRangeTheta) + " deg (brighter values nearer the horizon take the top colour)";
  }
  // The mirror direction (dphi = 180 deg) and the source (dphi = 0), in grid units.
  const double r = std::sqrt(2.0) * sin_deg(kHemisphereIncidence / 2) * kHemisphereSize / 2;
  const double centre = kHemisphereSize / 2.0;
  h.marks = {{centre + r, centre, "mirror"}, {centre - r, centre, "source"}};
  write_heat_map_png(dir + "/" + file, h);
  return {file, "BRDF (1/sr) of " + who + " over all reflected directions for theta_i = " + num(kHemisphereIncidence) +
                    " deg; viridis on a log10 scale" + range_text + "; white: no data. Lambert equal-area projection"
                    " (centre: the normal; rim: the horizon; radius sqrt(2) sin(theta_r / 2)). Left: source side (dphi = 0), "
                    "the cross marks the source direction; right: forward side (dphi = 180 deg), the cross marks the mirror "
                    "direction."};
}

}  // namespace

std::vector<double> in_plane_angles(double theta_i_deg, double step_deg) {
  const int n = static_cast<int>(std::floor(89.9 / step_deg + 1e-9));
  std::vector<double> a;
  // Rounded to 1e-6 deg, so that k * 0.1 lands on the double nearest the decimal (30, not 30.000000000000004).
  for (int k = -n; k <= n; ++k) a.push_back(std::round(k * step_deg * 1e6) / 1e6);
  for (double s : {theta_i_deg, -theta_i_deg})
    if (std::fabs(s) <= 89.9 && !std::binary_search(a.begin(), a.end(), s)) a.insert(std::lower_bound(a.begin(), a.end(), s), s);
  return a;
}

InPlaneCurve in_plane_curve(const Material& m, const ReferenceWeights& w, double theta_i_deg,
                            const std::vector<double>& theta_r_deg, const BrdfTable* table) {
  InPlaneCurve c;
  c.theta_i_deg = theta_i_deg;
  c.theta_r_deg = theta_r_deg;
  for (double tr : theta_r_deg) {
    // phi = 180 deg: a positive theta_r on the forward side, a negative one on the source side.
    const SignedGeometry s{Degrees(theta_i_deg), Degrees(tr), Degrees(180.0)};
    c.model.push_back(m.eval(w, BrdfGeometry::from_directions(s.wi(), s.wr())));
    if (table)
      c.table.push_back(
          table->lookup(BrdfTable::coords(std::fabs(tr), theta_i_deg, tr >= 0 ? 180.0 : 0.0, table->resolution())));
  }
  return c;
}

std::vector<double> hemisphere_brdf(const Material& m, const ReferenceWeights& w, double theta_i_deg, int size) {
  std::vector<double> v(static_cast<size_t>(size) * size, std::numeric_limits<double>::quiet_NaN());
  const Vec3 wi = direction(Degrees(theta_i_deg), Degrees(0.0));
  for (int row = 0; row < size; ++row)
    for (int col = 0; col < size; ++col) {
      const double x = 2.0 * (col + 0.5) / size - 1.0, y = 1.0 - 2.0 * (row + 0.5) / size;
      const double rho = std::hypot(x, y);
      if (rho > 1.0) continue;
      // x = -rho cos(dphi), y = rho sin(dphi): dphi = 0 to the left, 180 deg to the right.
      const double theta_r = 2.0 * std::asin(rho / std::sqrt(2.0)) * kDegPerRad;
      const double dphi = std::atan2(y, -x) * kDegPerRad;
      const Vec3 wr = direction(Degrees(theta_r), Degrees(dphi));
      v[static_cast<size_t>(row) * size + col] = m.eval(w, BrdfGeometry::from_directions(wi, wr)).total();
    }
  return v;
}

std::vector<BrdfFigure> write_brdf_views(const std::string& dir, const Material& m, const std::string& material_id,
                                         const Channel& ch, const BrdfTable* table) {
  const ReferenceWeights w = m.weights_for(ch);
  const std::string who = material_id + " " + m.info().name + ", channel " + ch.name;
  const std::string stem = "brdf_" + file_part(material_id) + "_" + file_part(ch.name) + "_";
  // The model every 0.1 deg, the table's lookups every 2 deg (as points).
  std::vector<InPlaneCurve> model, lookups;
  for (double ti : kViewIncidences) {
    model.push_back(in_plane_curve(m, w, ti, in_plane_angles(ti, 0.1), nullptr));
    if (table) lookups.push_back(in_plane_curve(m, w, ti, in_plane_angles(ti, 2.0), table));
  }
  return {in_plane_figure(dir, stem + "in_plane.svg", who, model, lookups, table),
          lobe_figure(dir, stem + "lobes.svg", who, model),
          hemisphere_figure(dir, stem + "hemisphere_" + num(kHemisphereIncidence) + ".png", who, m, w)};
}

}  // namespace nefbm
