#pragma once
// A tabulated BRDF: one (material, channel, resolution) over reflected theta_r,
// incident theta_i and relative azimuth |dphi|, sampled at cell centres of
// [0, 90) x [0, 90) in theta (interpolated in a coordinate bent near the pole:
// theta_coord) and at r azimuth nodes over [0, 180] deg (-dphi by
// symmetry) that include both ends and crowd toward 180, the forward side of
// the plane of incidence where a glossy lobe peaks: node k lies at
// |dphi| = 180 (1 - (1 - k / (r - 1))^2) (at 90 when r = 1). Near grazing a lobe
// is far narrower in |dphi| than in theta_N (docs/model.md, section 9): a node
// on 180 deg and spacing that falls to 180 / (r - 1)^2 there hold it, where
// cell centres, the last one half a uniform cell short of 180, missed it.
// Values in 1/sr.
//
// The paper's diffuse split: rho_d(theta_r) is the minimum of row theta_r,
// the rest of the row its specular residual.

#include <string>
#include <vector>

#include "model/material.h"
#include "tables/resolution.h"

namespace nefbm {

// Where a direction pair falls on the grid, as continuous coordinates (cell
// i's centre, or azimuth node i, is at i).
struct TableCoords {
  double row;     // theta_coord(theta_r, m)
  double column;  // theta_coord(theta_i, n)
  double azimuth; // u (r - 1), u = 1 - sqrt(1 - |dphi| / 180): node k is at k
};

// The angles a table is indexed by, in degrees: computed once per direction
// pair and shared by the tables of all three channels (whose resolutions may differ).
struct PairAngles {
  double theta_r_deg, theta_i_deg, dphi_deg;  // dphi in [0, 180]
};

class BrdfTable {
 public:
  BrdfTable(Resolution res, std::vector<double> values);

  const Resolution& resolution() const { return res_; }
  double d_theta_r_deg() const { return 90.0 / res_.m; }
  double d_theta_i_deg() const { return 90.0 / res_.n; }

  // The continuous coordinate along a theta axis of `cells` cells (centre j
  // at j): c = theta / d - 0.5, except that between centres j and j + 1 near
  // the pole the fraction s = c - j becomes s + a s (1 - s) / (2 j + 2), a = 1
  // up to kPoleBendDeg (the lower centre's theta) and falling linearly to 0 at
  // kPoleBendEndDeg. Against the measure sin(theta) d(theta) ~ theta d(theta),
  // linear interpolation in theta gives each upper centre h^2 / 12 less
  // weight (h = d in rad) than interpolation in theta^2 does; this bend takes
  // h^2 / 12 from centre 0 and hands it on centre by centre to the end of the
  // taper. Without it a lobe around the pole is over-counted by about
  // h^2 / (12 sigma^2) of its albedo, sigma its width (0804, s = 0.05: +2.35%
  // at 0 deg at 40x40x80; docs/model.md, section 9); constants stay exact.
  // Between two centres at or beyond kSecantFromDeg the fraction is linear in
  // sec(theta) instead, so the model's 1 / cos growth toward the horizon is
  // interpolated exactly (linear in theta it overshoots: +5% at 88 deg on an
  // 80-cell axis). From 80 deg rather than 85 it also holds a broad lobe's
  // lookup error between 80 and 85 deg, where it was most of l2_rel_85
  // (1101 0.00673 -> 0.00233 at 40x40x80; docs/model.md, section 9).
  static constexpr double kPoleBendDeg = 15.0, kPoleBendEndDeg = 35.0;
  static constexpr double kSecantFromDeg = 80.0;
  static double theta_coord(double theta_deg, int cells) {
    const double d = 90.0 / cells, c = theta_deg / d - 0.5;
    if (!(c > 0.0)) return c;  // also NaN
    const int j = static_cast<int>(c);
    const double lower = (j + 0.5) * d;
    if (lower >= kSecantFromDeg && j + 1 < cells) {
      const double sec0 = 1.0 / cos_deg(lower), sec1 = 1.0 / cos_deg(lower + d);
      return j + (1.0 / cos_deg(theta_deg) - sec0) / (sec1 - sec0);
    }
    if (lower >= kPoleBendEndDeg) return c;
    const double s = c - j, a = lower <= kPoleBendDeg ? 1.0 : (kPoleBendEndDeg - lower) / (kPoleBendEndDeg - kPoleBendDeg);
    return j + s + a * s * (1.0 - s) / (2.0 * j + 2.0);
  }
  // |dphi| of azimuth node k of r, degrees; and the warp behind it, |dphi| / 180
  // of u in [0, 1], with its derivative.
  static double phi_node_deg(int k, int r) { return r > 1 ? 180.0 * phi_warp(static_cast<double>(k) / (r - 1)) : 90.0; }
  static double phi_warp(double u) { return 1.0 - (1.0 - u) * (1.0 - u); }
  static double phi_warp_slope(double u) { return 2.0 * (1.0 - u); }

  // The grid value at cell (i, j, k) = (theta_r, theta_i, |dphi|), 1/sr.
  double value(int i, int j, int k) const { return values_[index(i, j, k)]; }
  double rho_d(int i) const { return rho_d_[i]; }
  double residual(int i, int j, int k) const { return values_[index(i, j, k)] - rho_d_[i]; }
  const std::vector<double>& values() const { return values_; }
  const std::vector<double>& rho_d() const { return rho_d_; }

  // Trilinear interpolation between cell centres and azimuth nodes (linear in
  // theta_coord along the theta axes, in u along the azimuth), clamped at the
  // theta edges. 1/sr.
  // Inline: it is on every sampled and evaluated direction's path.
  double lookup(const TableCoords& c) const {
    const Axis a = axis(c.row, res_.m), b = axis(c.column, res_.n), z = axis(c.azimuth, res_.r);
    const double p0 = plane(a.i0, b, z);
    return a.t > 0.0 ? (1 - a.t) * p0 + a.t * plane(a.i1, b, z) : p0;
  }
  // rho_d interpolated linearly along theta_r, as lookup() does for values.
  double rho_d_at(double row) const;

  // |phi_r - phi_i| in radians, [0, pi]. When wr is on the normal its azimuth
  // is taken as 0, the same convention the sampler uses.
  static double relative_azimuth(const Vec3& wr, const Vec3& wi);

  static TableCoords coords(double theta_r_deg, double theta_i_deg, double dphi_deg, const Resolution& res);
  static TableCoords coords(const PairAngles& a, const Resolution& res) {
    return coords(a.theta_r_deg, a.theta_i_deg, a.dphi_deg, res);
  }
  // From local directions (+z normal); both must be above the surface.
  static PairAngles angles(const Vec3& wr, const Vec3& wi);
  static TableCoords coords(const Vec3& wr, const Vec3& wi, const Resolution& res) { return coords(angles(wr, wi), res); }

  size_t bytes() const { return bytes_for(resolution()); }
  // What a table of resolution r holds: its M N R values and M row minima.
  static size_t bytes_for(const Resolution& r) { return (r.cells() + static_cast<size_t>(r.m)) * sizeof(double); }

  size_t index(int i, int j, int k) const {
    return (static_cast<size_t>(i) * res_.n + j) * res_.r + k;
  }

 private:
  // Clamped linear interpolation weights along one axis of `size` centres.
  struct Axis {
    int i0, i1;
    double t;
  };
  static Axis axis(double x, int size) {
    if (!(x > 0.0)) return {0, 0, 0.0};  // also catches NaN
    const double top = static_cast<double>(size - 1);
    if (x >= top) return {size - 1, size - 1, 0.0};
    const int i0 = static_cast<int>(x);
    return {i0, i0 + 1, x - i0};
  }
  // Bilinear in (theta_i, |dphi|) on row i.
  double plane(int i, const Axis& b, const Axis& z) const {
    const double* v0 = &values_[index(i, b.i0, 0)];
    const double* v1 = &values_[index(i, b.i1, 0)];
    return (1 - b.t) * ((1 - z.t) * v0[z.i0] + z.t * v0[z.i1]) + b.t * ((1 - z.t) * v1[z.i0] + z.t * v1[z.i1]);
  }

  Resolution res_;
  std::vector<double> values_;  // m x n x r, row-major
  std::vector<double> rho_d_;   // m
};

// Builds one table per channel weight set at one resolution, in parallel
// (TBB). Each grid point costs one model evaluation per reference wavelength,
// shared by all channels. Throws std::runtime_error if the model yields a
// non-finite value (a bug: the model is finite for every valid input);
// denormal values are flushed to 0.
std::vector<BrdfTable> build_tables(const Material& m, const std::vector<ReferenceWeights>& channels,
                                    Resolution res);

// The table's own directional albedo seen from theta_r (the white-furnace
// view): integral over wi of lookup(theta_r, wi) cos theta_i dw_i, exactly for
// the interpolated table up to a 4-point Gauss rule in theta_i per piece
// between centres (between azimuth nodes the integrand is quadratic in u:
// 2-point Gauss is exact).
double table_albedo(const BrdfTable& t, double theta_r_deg);

}  // namespace nefbm
