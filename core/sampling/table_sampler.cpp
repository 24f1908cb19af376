#include "sampling/table_sampler.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include <tbb/parallel_for.h>

#include "numeric/quadrature.h"
#include "numeric/warp.h"
#include "util/angle.h"

namespace nefbm {

namespace {

// What share of a theta_i cell's measure lookup() takes from the centres of
// the cell below it, its own and the one above: it interpolates linearly
// between centres, so over the cell's lower half the centre below weighs from
// 1/2 at the edge down to 0 at the cell's centre. At the first and last cell
// the outer half takes the cell's own centre (lookup() clamps there).
struct Stencil {
  double below = 0.0, own = 0.0, above = 0.0;
};

// theta_i: in projected solid angle over theta, integral of sin cos dtheta;
// `whole` is each column's (sin^2 theta_1 - sin^2 theta_0) / 2. lookup()
// weighs the centre below by j - c and the one above by c - j, c =
// BrdfTable::theta_coord (linear in theta but for its bend near the pole).
std::vector<Stencil> theta_stencils(int n, const std::vector<double>& whole) {
  const double d = 90.0 / n;  // deg
  const auto measure = [](double t) { return sin_deg(t) * cos_deg(t) * kRadPerDeg; };
  std::vector<Stencil> s(n);
  for (int j = 0; j < n; ++j) {
    const double lo = j * d, mid = lo + d / 2, hi = lo + d;
    const auto c = [n](double t) { return BrdfTable::theta_coord(t, n); };
    const double below = j > 0 ? integrate([&](double t) { return (j - c(t)) * measure(t); }, lo, mid, 1e-14).value : 0.0;
    const double above =
        j + 1 < n ? integrate([&](double t) { return (c(t) - j) * measure(t); }, mid, hi, 1e-14).value : 0.0;
    s[j] = {below, whole[j] - below - above, above};
  }
  return s;
}

// |dphi|: a cell lies between two azimuth nodes, where lookup() is linear in
// u; the integral over the cell, in rad, of the lower node's weight (1 - t)
// and of the upper's, t. The integrand is quadratic in u (d|dphi|/du is
// linear): 2-point Gauss is exact. With one node, the cell is [0, 180] deg.
struct PhiStencil {
  double lower = 0.0, upper = 0.0;
};
std::vector<PhiStencil> phi_stencils(int r) {
  if (r == 1) return {{kPi, 0.0}};
  std::vector<PhiStencil> s(r - 1);
  const double x2 = 1.0 / std::sqrt(3.0), h = 0.5 / (r - 1);
  for (int c = 0; c + 1 < r; ++c)
    for (double x : {-x2, x2}) {
      const double t = 0.5 + 0.5 * x, u = (c + t) / (r - 1), d = h * kPi * BrdfTable::phi_warp_slope(u);
      s[c].lower += (1.0 - t) * d;
      s[c].upper += t * d;
    }
  return s;
}

// The map draws each cell with its weight's share, to 1e-12.
void check_reconstruction(const AliasMap& a, const std::vector<double>& w, int row) {
  if (a.empty()) return;
  double worst = 0.0;
  for (size_t c = 0; c < w.size(); ++c) worst = std::max(worst, std::fabs(a.pmf(c) - w[c] / a.total()));
  if (!(worst <= 1e-12))
    throw SamplerCheckError("alias map of row " + std::to_string(row) + " reconstructs its PMF only to " +
                            std::to_string(worst));
}

}  // namespace

TableSampler::TableSampler(const BrdfTable& table) : table_(&table) {
  init_geometry();
  const Resolution& res = table.resolution();
  std::vector<double> column_measure(res.n);
  for (int j = 0; j < res.n; ++j) column_measure[j] = 0.5 * columns_[j].sin2_width;
  const std::vector<Stencil> st = theta_stencils(res.n, column_measure);
  const std::vector<PhiStencil> sp = phi_stencils(res.r);
  rows_.resize(res.m);
  try {
    tbb::parallel_for(0, res.m, [&](int i) {
      // A cell's weight: the residual as lookup() interpolates it, integrated
      // over the cell's projected solid angle. So every direction where the
      // table's value exceeds its row's rho_d can be sampled, the edge of a
      // lobe narrower than a cell too (a weight of the centre's residual alone
      // would miss it: with rho_d = 0, a biased estimate).
      // The stencil is separable: along |dphi| first, then along theta_i. An
      // edge's missing neighbour has weight 0 (its index clamped to the edge).
      const int pc = phi_count_;
      const size_t cells = row_cells(res);
      std::vector<double> along_phi(cells), w(cells);
      for (int j = 0; j < res.n; ++j)
        for (int c = 0; c < pc; ++c)
          along_phi[j * pc + c] =
              sp[c].lower * table.residual(i, j, c) + sp[c].upper * table.residual(i, j, std::min(c + 1, res.r - 1));
      for (int j = 0; j < res.n; ++j) {
        const double* lo = &along_phi[std::max(j - 1, 0) * pc];
        const double* own = &along_phi[j * pc];
        const double* hi = &along_phi[std::min(j + 1, res.n - 1) * pc];
        for (int c = 0; c < pc; ++c) w[j * pc + c] = st[j].below * lo[c] + st[j].own * own[c] + st[j].above * hi[c];
      }
      rows_[i] = AliasMap(w);
      check_reconstruction(rows_[i], w, i);
    });
  } catch (const std::invalid_argument& e) {  // weights whose sum overflows: no usable maps
    throw SamplerCheckError(std::string("alias maps: ") + e.what());
  }
  self_check();
}

TableSampler::TableSampler(const BrdfTable& table, std::vector<AliasMap> rows)
    : table_(&table), rows_(std::move(rows)) {
  const Resolution& res = table.resolution();
  if (rows_.size() != static_cast<size_t>(res.m)) throw SamplerCheckError("alias maps: wrong number of rows");
  for (const AliasMap& a : rows_)
    if (a.size() != row_cells(res)) throw SamplerCheckError("alias maps: wrong row size");
  init_geometry();
  self_check();
}

void TableSampler::init_geometry() {
  const Resolution& res = table_->resolution();
  phi_count_ = phi_cells(res.r);
  std::vector<double> sin2_edges(res.n + 1);
  for (int j = 0; j <= res.n; ++j) {
    const double s = sin_deg(j * 90.0 / res.n);
    sin2_edges[j] = s * s;
  }
  sin2_edges[res.n] = 1.0;
  columns_.resize(res.n);
  for (int j = 0; j < res.n; ++j) {
    const double c = cos_deg(j * 90.0 / res.n);
    // A cell's projected solid angle: the integral of cos sin dtheta dphi,
    // (sin^2 theta_1 - sin^2 theta_0) / 2 * dphi.
    const double width = sin2_edges[j + 1] - sin2_edges[j];
    columns_[j] = {sin2_edges[j], width, c * c, 1.0 / width};
  }
  theta_cells_ = IntervalIndex(std::move(sin2_edges));
  // The |dphi| cells' edges: the azimuth nodes, or 0 and 180 deg about a lone node.
  std::vector<double> edge_deg(phi_count_ + 1);
  for (int c = 0; c <= phi_count_; ++c) edge_deg[c] = res.r > 1 ? BrdfTable::phi_node_deg(c, res.r) : 180.0 * c;
  phi_edge_turns_.resize(phi_count_ + 1);
  inv_phi_width_.resize(phi_count_);
  std::vector<double> minus_cos(phi_count_ + 1);  // -cos of the edges: increasing
  for (int c = 0; c <= phi_count_; ++c) {
    phi_edge_turns_[c] = edge_deg[c] / 360.0;
    minus_cos[c] = -cos_deg(edge_deg[c]);
    if (c < phi_count_) inv_phi_width_[c] = 1.0 / ((edge_deg[c + 1] - edge_deg[c]) * kRadPerDeg);
  }
  phi_cells_ = IntervalIndex(std::move(minus_cos));
}

size_t TableSampler::bytes() const {
  size_t b = columns_.size() * sizeof(Column) + (phi_edge_turns_.size() + inv_phi_width_.size()) * sizeof(double);
  for (const AliasMap& a : rows_) b += a.bytes();
  return b;
}

int TableSampler::empty_rows() const {
  return static_cast<int>(std::count_if(rows_.begin(), rows_.end(), [](const AliasMap& a) { return a.empty(); }));
}

TableSampler::Orientation TableSampler::orientation(const Vec3& wr) {
  Orientation o;
  o.wr = wr;
  if (!(wr.z > 0.0)) return o;
  o.valid = true;
  const double sxy = std::sqrt(wr.x * wr.x + wr.y * wr.y);
  if (sxy > 0.0) o.cos_phi = wr.x / sxy, o.sin_phi = wr.y / sxy;
  o.theta_r = std::atan2(sxy, wr.z);
  return o;
}

TableSampler::Receiver TableSampler::receiver(const Orientation& o) const {
  Receiver r{o, {}, false};
  if (!o.valid) return r;
  const int m = table_->resolution().m;
  RowMix& mix = r.mix;
  mix.row = BrdfTable::theta_coord(o.theta_r * kDegPerRad, m);
  if (!(mix.row > 0.0)) {
    mix.i0 = mix.i1 = 0;
    mix.w0 = 1.0;
  } else if (mix.row >= m - 1) {
    mix.i0 = mix.i1 = m - 1;
    mix.w0 = 1.0;
  } else {
    mix.i0 = static_cast<int>(mix.row);
    mix.i1 = mix.i0 + 1;
    mix.w1 = mix.row - mix.i0;
    mix.w0 = 1.0 - mix.w1;
  }
  // A row without residual mass cannot be sampled: the other row takes its share.
  if (rows_[mix.i0].empty()) mix.w0 = 0.0;
  if (rows_[mix.i1].empty()) mix.w1 = 0.0;
  const double sum = mix.w0 + mix.w1;
  if (!(sum > 0.0)) return r;
  mix.w0 /= sum;
  mix.w1 /= sum;
  r.samplable = true;
  return r;
}

SampledDirection TableSampler::sample(const Receiver& r, const std::array<double, 4>& u) const {
  SampledDirection s;
  if (!r.samplable) return s;
  const RowMix& mix = r.mix;
  // The row, then the sign of dphi from where u[0] falls in that row's share.
  const bool second = !(u[0] < mix.w0);
  const double start = second ? mix.w0 : 0.0, share = second ? mix.w1 : mix.w0;
  const bool negative = u[0] - start >= 0.5 * share;
  const AliasMap::Sample cell = rows_[second ? mix.i1 : mix.i0].sample(u[1]);
  const int j = static_cast<int>(cell.index) / phi_count_, k = static_cast<int>(cell.index) % phi_count_;
  const Column& col = columns_[j];
  // Uniform in projected solid angle inside the cell: sin^2 theta_i uniform.
  const double step = u[2] * col.sin2_width;
  const double sin_t = std::sqrt(col.sin2_lo + step), cos_t = std::sqrt(std::max(0.0, col.cos2_lo - step));
  // phi_i = phi_r - dphi for the positive sign, phi_r + dphi for the negative.
  const SinCos dphi = turn(phi_edge_turns_[k] + u[3] * (phi_edge_turns_[k + 1] - phi_edge_turns_[k]));
  const double c = dphi.cos, sn = negative ? dphi.sin : -dphi.sin;
  const Orientation& o = r.o;
  s.wi = {sin_t * (o.cos_phi * c - o.sin_phi * sn), sin_t * (o.sin_phi * c + o.cos_phi * sn), cos_t};
  s.pdf = cos_t * inv_two_area(j, k) * (mix.w0 * rows_[mix.i0].pmf(cell.index) + mix.w1 * rows_[mix.i1].pmf(cell.index));
  s.valid = s.pdf > 0.0;  // cos_t is 0 only on the horizon
  return s;
}

TableSampler::Incident TableSampler::incident(const Orientation& o, const Vec3& wi) {
  // |dphi| by its cosine, compared with the cells' edge cosines (no atan2).
  const double sin2 = wi.x * wi.x + wi.y * wi.y, sxy = std::sqrt(sin2);
  return {wi, sin2, sxy > 0.0 ? -(o.cos_phi * wi.x + o.sin_phi * wi.y) / sxy : -1.0};
}

double TableSampler::pdf(const Receiver& r, const Incident& in) const {
  if (!r.samplable || !(in.wi.z > 0.0)) return 0.0;
  const RowMix& mix = r.mix;
  // The same cell as sample() drew, up to rounding on an edge.
  const int j = theta_cells_.find(in.sin2_theta);
  const int c = phi_cells_.find(in.minus_cos_dphi);
  const size_t cell = static_cast<size_t>(j) * phi_count_ + c;
  return in.wi.z * inv_two_area(j, c) * (mix.w0 * rows_[mix.i0].pmf(cell) + mix.w1 * rows_[mix.i1].pmf(cell));
}

void TableSampler::self_check() const {
  // The pdf at each cell centre, for wr at each row centre, integrated over
  // the hemisphere with each cell's exact measure (pdf / cos theta_i is
  // constant inside a cell, whose integral of cos theta_i is 2 A_cell).
  const Resolution& res = table_->resolution();
  std::vector<SinCos> phi_mid(phi_count_);
  for (int c = 0; c < phi_count_; ++c) phi_mid[c] = turn(0.5 * (phi_edge_turns_[c] + phi_edge_turns_[c + 1]));
  std::vector<double> integral(res.m, 0.0);
  tbb::parallel_for(0, res.m, [&](int i) {
    if (rows_[i].empty()) return;
    const Receiver rc = receiver(direction(Degrees((i + 0.5) * 90.0 / res.m), Degrees(0.0)));
    double sum = 0.0;
    for (int j = 0; j < res.n; ++j) {
      const double st = std::sqrt(columns_[j].sin2_lo + 0.5 * columns_[j].sin2_width), ct = std::sqrt(1.0 - st * st);
      for (int c = 0; c < phi_count_; ++c) {
        const Vec3 wi{st * phi_mid[c].cos, st * phi_mid[c].sin, ct};
        sum += pdf(rc, wi) / wi.z / inv_two_area(j, c);
      }
    }
    integral[i] = sum;
  });
  for (int i = 0; i < res.m; ++i) {
    if (rows_[i].empty()) continue;
    if (!(std::fabs(integral[i] - 1.0) <= 1e-12))
      throw SamplerCheckError("sampler pdf at row " + std::to_string(i) + " integrates to " +
                              std::to_string(integral[i]) + ", not 1");
  }
}

}  // namespace nefbm
