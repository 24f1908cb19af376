#include "tables/brdf_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "numeric/denormal.h"
#include "numeric/vec3.h"

namespace nefbm {

BrdfTable::BrdfTable(Resolution res, std::vector<double> values)
    : res_(res), values_(std::move(values)), rho_d_(res.m, 0.0) {
  if (values_.size() != res_.cells()) throw std::invalid_argument("table size does not match its resolution");
  const size_t row = static_cast<size_t>(res_.n) * res_.r;
  for (int i = 0; i < res_.m; ++i)
    rho_d_[i] = *std::min_element(values_.begin() + i * row, values_.begin() + (i + 1) * row);
}

TableCoords BrdfTable::coords(double theta_r, double theta_i, double dphi, const Resolution& res) {
  const double v = std::min(1.0, std::fabs(dphi) / 180.0);
  const double azimuth = res.r > 1 ? (1.0 - std::sqrt(1.0 - v)) * (res.r - 1) : 0.0;
  return {theta_coord(theta_r, res.m), theta_coord(theta_i, res.n), azimuth};
}

double BrdfTable::relative_azimuth(const Vec3& wr, const Vec3& wi) {
  double rx = wr.x, ry = wr.y;
  if (rx == 0.0 && ry == 0.0) rx = 1.0;
  return std::atan2(std::fabs(rx * wi.y - ry * wi.x), rx * wi.x + ry * wi.y);
}

PairAngles BrdfTable::angles(const Vec3& wr, const Vec3& wi) {
  return {polar_angle(wr) * kDegPerRad, polar_angle(wi) * kDegPerRad, relative_azimuth(wr, wi) * kDegPerRad};
}

double BrdfTable::rho_d_at(double row) const {
  const Axis a = axis(row, res_.m);
  return (1 - a.t) * rho_d_[a.i0] + a.t * rho_d_[a.i1];
}

std::vector<BrdfTable> build_tables(const Material& m, const std::vector<ReferenceWeights>& channels,
                                    Resolution res) {
  const size_t refs = m.references().size();
  std::vector<std::vector<double>> values(channels.size(), std::vector<double>(res.cells()));
  // A reference is evaluated only if some channel gives it weight.
  std::vector<bool> used(refs, false);
  for (const ReferenceWeights& w : channels)
    for (size_t j = 0; j < refs; ++j) used[j] = used[j] || w.c[j] != 0.0;
  // The grid's directions, computed once rather than once per cell.
  const double dr = 90.0 / res.m, di = 90.0 / res.n;
  std::vector<Vec3> incident(res.n), reflected(static_cast<size_t>(res.m) * res.r);
  for (int j = 0; j < res.n; ++j) incident[j] = direction(Degrees((j + 0.5) * di), Degrees(0.0));
  for (int i = 0; i < res.m; ++i)
    for (int k = 0; k < res.r; ++k) reflected[i * res.r + k] = direction(Degrees((i + 0.5) * dr), Degrees(BrdfTable::phi_node_deg(k, res.r)));
  tbb::parallel_for(0, res.m * res.n, [&](int ij) {
    const int i = ij / res.n, j = ij % res.n;
    const Vec3 wi = incident[j];
    std::vector<double> rho(refs, 0.0);
    for (int k = 0; k < res.r; ++k) {
      const Vec3 wr = reflected[i * res.r + k];
      const BrdfGeometry g = BrdfGeometry::from_directions(wi, wr);
      for (size_t q = 0; q < refs; ++q) rho[q] = used[q] ? m.references()[q].eval(g).total() : 0.0;
      const size_t at = (static_cast<size_t>(i) * res.n + j) * res.r + k;
      for (size_t c = 0; c < channels.size(); ++c) {
        double v = 0.0;
        for (size_t q = 0; q < refs; ++q) v += channels[c].c[q] * rho[q];
        if (!std::isfinite(v))
          throw std::runtime_error("non-finite model value in table of " + m.id() + " at cell " +
                                   std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k));
        values[c][at] = flush_denormal(v);
      }
    }
  });
  std::vector<BrdfTable> tables;
  tables.reserve(channels.size());
  for (auto& v : values) tables.emplace_back(res, std::move(v));
  return tables;
}

double table_albedo(const BrdfTable& t, double theta_r_deg) {
  // At fixed theta_r the lookup is bilinear in (theta_coord, u) between cell
  // centres and azimuth nodes, and constant beyond the outer theta centres:
  // integrate piece by piece, 2-point Gauss in u with the weight d|dphi|/du
  // (linear in u, so exact) and 4-point Gauss in theta_i.
  static const double x4[4] = {-0.861136311594053, -0.339981043584856, 0.339981043584856, 0.861136311594053};
  static const double w4[4] = {0.347854845137454, 0.652145154862546, 0.652145154862546, 0.347854845137454};
  static const double x2 = 0.577350269189626;
  const Resolution& res = t.resolution();
  auto breaks = [](int cells, double span) {
    std::vector<double> b{0.0};
    for (int c = 0; c < cells; ++c) b.push_back((c + 0.5) * span / cells);
    b.push_back(span);
    return b;
  };
  const std::vector<double> tb = breaks(res.n, 90.0);
  // The azimuth's Gauss points and weights (rad), shared by every theta_i.
  std::vector<std::pair<double, double>> phi_points;
  const int pieces = std::max(1, res.r - 1);
  for (int k = 0; k < pieces; ++k) {
    const double u0 = static_cast<double>(k) / pieces, h = 0.5 / pieces, mid = u0 + h;
    for (double s : {-x2, x2}) {
      const double u = mid + s * h;
      phi_points.emplace_back(180.0 * BrdfTable::phi_warp(u), h * kPi * BrdfTable::phi_warp_slope(u));
    }
  }
  double sum = 0.0;
  for (size_t a = 0; a + 1 < tb.size(); ++a) {
    const double t0 = tb[a], t1 = tb[a + 1];
    for (int q = 0; q < 4; ++q) {
      const double ti = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * x4[q];
      const SinCos sc = sincos_deg(ti);
      const double wt = w4[q] * 0.5 * (t1 - t0) * kRadPerDeg * sc.cos * sc.sin;
      double inner = 0.0;
      for (const auto& [phi, weight] : phi_points) inner += weight * t.lookup(BrdfTable::coords(theta_r_deg, ti, phi, res));
      sum += wt * inner;
    }
  }
  return 2.0 * sum;  // both signs of dphi
}

}  // namespace nefbm
