#include "sampling/table_sampler.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include <tbb/parallel_for.h>

#include "numeric/quadrature.h"

namespace nefbm {

namespace {

// What share of a cell's measure lookup() takes from the centres of the cell
// below it, its own and the one above along one axis: it interpolates linearly
// between centres, so over the cell's lower half the centre below weighs from
// 1/2 at the edge down to 0 at the cell's centre. At the first and last cell
// the outer half takes the cell's own centre (lookup() clamps there).
struct Stencil {
  double below = 0.0, own = 0.0, above = 0.0;
};

// theta_i: in projected solid angle over theta, integral of sin cos dtheta;
// `whole` is each column's (sin^2 theta_1 - sin^2 theta_0) / 2.
std::vector<Stencil> theta_stencils(int n, const std::vector<double>& whole) {
  const double d = kPi / 2 / n;  // rad
  const auto measure = [](double t) { return std::sin(t) * std::cos(t); };
  std::vector<Stencil> s(n);
  for (int j = 0; j < n; ++j) {
    const double lo = j * d, mid = lo + d / 2, hi = lo + d;
    const double below = j > 0 ? integrate([&](double t) { return (mid - t) / d * measure(t); }, lo, mid, 1e-14).value : 0.0;
    const double above = j + 1 < n ? integrate([&](double t) { return (t - mid) / d * measure(t); }, mid, hi, 1e-14).value : 0.0;
    s[j] = {below, whole[j] - below - above, above};
  }
  return s;
}

// |dphi|: uniform, so 1/8, 3/4 and 1/8 of the cell's width.
std::vector<Stencil> phi_stencils(int r) {
  std::vector<Stencil> s(r);
  for (int k = 0; k < r; ++k) {
    const double below = k > 0 ? 0.125 : 0.0, above = k + 1 < r ? 0.125 : 0.0;
    s[k] = {below, 1.0 - below - above, above};
  }
  return s;
}

}  // namespace

TableSampler::TableSampler(const BrdfTable& table) : table_(&table) {
  init_geometry();
  const Resolution& res = table.resolution();
  std::vector<double> column_measure(res.n);
  for (int j = 0; j < res.n; ++j) column_measure[j] = proj_area_[j] / d_phi_rad_;
  const std::vector<Stencil> st = theta_stencils(res.n, column_measure), sp = phi_stencils(res.r);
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
      const size_t cells = static_cast<size_t>(res.n) * res.r;
      std::vector<double> along_phi(cells), w(cells);
      for (int j = 0; j < res.n; ++j)
        for (int k = 0; k < res.r; ++k) {
          const int below = std::max(k - 1, 0), above = std::min(k + 1, res.r - 1);
          along_phi[j * res.r + k] = sp[k].below * table.residual(i, j, below) + sp[k].own * table.residual(i, j, k) +
                                     sp[k].above * table.residual(i, j, above);
        }
      for (int j = 0; j < res.n; ++j) {
        const double* lo = &along_phi[std::max(j - 1, 0) * res.r];
        const double* own = &along_phi[j * res.r];
        const double* hi = &along_phi[std::min(j + 1, res.n - 1) * res.r];
        for (int k = 0; k < res.r; ++k)
          w[j * res.r + k] = (st[j].below * lo[k] + st[j].own * own[k] + st[j].above * hi[k]) * d_phi_rad_;
      }
      rows_[i] = AliasMap(w);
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
    if (a.size() != static_cast<size_t>(res.n) * res.r) throw SamplerCheckError("alias maps: wrong row size");
  init_geometry();
  self_check();
}

void TableSampler::init_geometry() {
  const Resolution& res = table_->resolution();
  d_phi_rad_ = kPi / res.r;
  signed_d_phi_ = {-d_phi_rad_, d_phi_rad_};
  cells_ = AliasMap::Layout(static_cast<size_t>(res.n) * res.r);
  sin2_edges_.resize(res.n + 1);
  for (int j = 0; j <= res.n; ++j) {
    const double s = sin_deg(j * 90.0 / res.n);
    sin2_edges_[j] = s * s;
  }
  sin2_edges_[res.n] = 1.0;
  phi_turns_.resize(2 * static_cast<size_t>(res.r));
  for (int k = 0; k < res.r; ++k) {
    const SinCos e = sincos_deg(k * 180.0 / res.r);
    phi_turns_[2 * k] = {splat(e.cos), signed_sin(-e.sin)};
    phi_turns_[2 * k + 1] = {splat(e.cos), signed_sin(e.sin)};
  }
  theta_cells_ = IntervalIndex(sin2_edges_);
  std::vector<double> minus_cos(res.r + 1);  // -cos of |dphi| cell edges: increasing
  for (int k = 0; k <= res.r; ++k) minus_cos[k] = -cos_deg(k * 180.0 / res.r);
  phi_cells_ = IntervalIndex(std::move(minus_cos));
  // Integral of cos sin d theta d phi over a cell: (sin^2 t1 - sin^2 t0)/2 * d phi.
  proj_area_.resize(res.n);
  for (int j = 0; j < res.n; ++j) proj_area_[j] = 0.5 * (sin2_edges_[j + 1] - sin2_edges_[j]) * d_phi_rad_;
  // pdf / cos theta in a cell is its probability over 2 A (both signs of dphi).
  columns_.resize(res.n);
  for (int j = 0; j < res.n; ++j) {
    const SinCos lower = sincos_deg(j * 90.0 / res.n);
    columns_[j] = {sin2_edges_[j], sin2_edges_[j + 1] - sin2_edges_[j], lower.cos * lower.cos, lower, 0.5 / proj_area_[j]};
  }
  // Exact for every cell index below n * r: see kReciprocalShift.
  if (static_cast<uint64_t>(res.n) * res.r * res.r >= (uint64_t{1} << kReciprocalShift))
    throw SamplerCheckError("table too large for the sampler's cell indexing");
  r_reciprocal_ = (uint64_t{1} << kReciprocalShift) / res.r + 1;
  r_ = res.r;
  d_theta_rad_ = kPi / 2 / res.n;
  rows_per_rad_ = res.m / (kPi / 2);
  theta_cells_per_rad_ = res.n / (kPi / 2);
  small_theta_cells_ = d_theta_rad_ <= kSmallAngleMax / 2;
  phi_series_ = d_phi_rad_ <= kTinyAngleMax ? PhiSeries::tiny : d_phi_rad_ <= kSmallAngleMax ? PhiSeries::small : PhiSeries::library;
}

size_t TableSampler::bytes() const {
  size_t b = 0;
  for (const AliasMap& a : rows_) b += a.bytes();
  return b + columns_.size() * sizeof(Column) + (sin2_edges_.size() + proj_area_.size()) * sizeof(double) +
         phi_turns_.size() * sizeof(EdgeTurn);
}

int TableSampler::empty_rows() const {
  return static_cast<int>(std::count_if(rows_.begin(), rows_.end(), [](const AliasMap& a) { return a.empty(); }));
}

TableSampler::Orientation TableSampler::orientation(const Vec3& wr) {
  Orientation o;
  o.wr = wr;
  if (!(wr.z > 0.0)) return o;
  o.valid = true;
  const double sr = std::sqrt(wr.x * wr.x + wr.y * wr.y);
  if (sr > 0.0) {
    const double inv = 1.0 / sr;
    o.cos_phi = wr.x * inv, o.sin_phi = wr.y * inv;
  }
  o.theta_r = polar_angle(wr, sr);
  return o;
}

TableSampler::Incident TableSampler::incident(const Orientation& o, const Vec3& wi) {
  Incident in;
  in.wi = wi;
  in.sin2_theta = wi.x * wi.x + wi.y * wi.y;
  // |dphi| by its cosine, compared with the cells' edge cosines: no atan2,
  // and the same cell as sample() up to rounding on an edge.
  const double sxy = std::sqrt(in.sin2_theta);
  in.minus_cos_dphi = sxy > 0.0 ? -(o.cos_phi * wi.x + o.sin_phi * wi.y) / sxy : -1.0;
  return in;
}

TableSampler::Receiver TableSampler::receiver(const Vec3& wr) const { return receiver(orientation(wr)); }

TableSampler::Receiver TableSampler::receiver(const Orientation& o) const {
  if (!o.valid) return Receiver{o};
  const int m = table_->resolution().m;
  RowMix mix;
  mix.row = o.theta_r * rows_per_rad_ - 0.5;
  if (!(mix.row > 0.0)) {
    mix.i0 = mix.i1 = 0;
    mix.w0 = 1.0, mix.w1 = 0.0;
  } else if (mix.row >= m - 1) {
    mix.i0 = mix.i1 = m - 1;
    mix.w0 = 1.0, mix.w1 = 0.0;
  } else {
    mix.i0 = static_cast<int>(mix.row);
    mix.i1 = mix.i0 + 1;
    mix.w1 = mix.row - mix.i0;
    mix.w0 = 1.0 - mix.w1;
  }
  // A row without residual mass cannot be sampled: the other row takes its share.
  const AliasMap &r0 = rows_[mix.i0], &r1 = rows_[mix.i1];
  if (r0.empty()) mix.w0 = 0.0;
  if (r1.empty()) mix.w1 = 0.0;
  const double sum = mix.w0 + mix.w1;
  if (sum > 0.0 && sum != 1.0) {  // (x / 1 is x: no division in the common case)
    mix.w0 /= sum;
    mix.w1 /= sum;
  }
  // Every field written once, not zeroed first.
  return Receiver{o,
                  mix,
                  sum > 0.0,
                  splat(o.cos_phi),
                  signed_sin(o.sin_phi),
                  {0.5 * mix.w0, mix.w0 + 0.5 * mix.w1},
                  {static_cast<uint32_t>(mix.i0), static_cast<uint32_t>(mix.i1)},
                  {r0.bins().data(), r1.bins().data()},
                  r0.pmf().data(),
                  r1.pmf().data()};
}

TableSampler::Cell TableSampler::cell_of(const Incident& wi) const {
  const int j = theta_cells_.find(wi.sin2_theta);
  return {j, j * table_->resolution().r + phi_cells_.find(wi.minus_cos_dphi)};
}

double TableSampler::pdf(const Receiver& rc, const Incident& wi) const {
  if (!rc.samplable || !(wi.wi.z > 0.0)) return 0.0;
  const RowMix& mix = rc.mix;
  const Cell c = cell_of(wi);
  return wi.wi.z * columns_[c.j].inv_two_area * (mix.w0 * rc.pmf0[c.index] + mix.w1 * rc.pmf1[c.index]);
}

void TableSampler::self_check() const {
  const Resolution& res = table_->resolution();
  for (int i = 0; i < res.m; ++i) {
    if (rows_[i].empty()) continue;
    const std::vector<double> got = rows_[i].reconstruct();
    double worst = 0.0;
    for (size_t c = 0; c < got.size(); ++c) worst = std::max(worst, std::fabs(got[c] - rows_[i].pmf(c)));
    if (!(worst <= 1e-12))
      throw SamplerCheckError("alias map of row " + std::to_string(i) + " reconstructs its PMF only to " +
                              std::to_string(worst));
  }
  // The pdf, read back through pdf() at each cell centre for wr at each row
  // centre, integrated over the hemisphere with each cell's exact measure
  // (pdf / cos theta is constant inside a cell; the cell's integral of cos is 2 A).
  std::vector<double> integral(res.m, 0.0);
  std::vector<SinCos> theta_mid(res.n), phi_mid(res.r);
  for (int j = 0; j < res.n; ++j) {
    const double st = std::sqrt(0.5 * (sin2_edges_[j] + sin2_edges_[j + 1]));
    theta_mid[j] = {st, std::sqrt(1.0 - st * st)};
  }
  for (int k = 0; k < res.r; ++k) phi_mid[k] = {std::sin((k + 0.5) * d_phi_rad_), std::cos((k + 0.5) * d_phi_rad_)};
  tbb::parallel_for(0, res.m, [&](int i) {
    if (rows_[i].empty()) return;
    const Receiver rc = receiver(direction(Degrees((i + 0.5) * 90.0 / res.m), Degrees(0.0)));
    double sum = 0.0;
    for (int j = 0; j < res.n; ++j)
      for (int k = 0; k < res.r; ++k) {
        const Vec3 wi{theta_mid[j].sin * phi_mid[k].cos, theta_mid[j].sin * phi_mid[k].sin, theta_mid[j].cos};
        sum += pdf(rc, wi) / wi.z * 2.0 * proj_area_[j];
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
