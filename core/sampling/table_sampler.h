#pragma once
// Importance sampling of a table's specular residual, as the paper does: one
// alias map per theta_r row over its N x R cells, weight = residual x the
// cell's exact projected solid angle. The residual is the one lookup()
// returns: interpolated between cell centres, integrated over the cell (for a
// residual that is constant around the cell, its centre's value x the cell's
// projected solid angle). Weighing by the centre's value alone leaves the
// edge of a lobe narrower than a cell unsampled where the lookup is > 0.
//
// Densities are per unit solid angle of wi (1/sr), cosine not included; a pdf
// of 0 (or valid == false) means the strategy cannot produce that direction.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "numeric/double2.h"
#include "numeric/interval_index.h"
#include "numeric/small_angle.h"
#include "sampling/alias_map.h"
#include "tables/brdf_table.h"
#include "util/angle.h"

namespace nefbm {

// A failed self-check: the artifact is unusable and must not be used.
struct SamplerCheckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A sampled direction and its density: what a path needs to continue and
// weigh it (the BRDF value it gets from eval, with every channel's).
struct SampledDirection {
  Vec3 wi;
  double pdf = 0.0;   // density of what was actually done, 1/sr
  bool valid = false;
};

struct DirectionSample {
  Vec3 wi;
  double value = 0.0;  // the table's BRDF at (wr, wi), 1/sr
  double pdf = 0.0;    // density of what was actually done, 1/sr
  bool valid = false;
};

class TableSampler {
 public:
  // Builds and self-checks the alias maps (reconstruction to 1e-12, pdf
  // integrating to 1 over the hemisphere); SamplerCheckError if either fails.
  explicit TableSampler(const BrdfTable& table);
  // From alias maps read back from a cache file; checked the same way.
  TableSampler(const BrdfTable& table, std::vector<AliasMap> rows);

  const std::vector<AliasMap>& rows() const { return rows_; }

  const BrdfTable& table() const { return *table_; }

  // The residual albedo and the row weights at wr, as sample() mixes them.
  struct RowMix {
    int i0, i1;
    double w0, w1;  // renormalized over non-empty rows; both 0 if neither has mass
    double row;     // continuous row coordinate
  };

  // What a receiver direction gives every table, whatever its resolution:
  // its azimuth and polar angle. A material of three channels computes it
  // once for all three.
  struct Orientation {
    Vec3 wr;
    double cos_phi = 1.0, sin_phi = 0.0;  // of wr's azimuth (0 on the normal)
    double theta_r = 0.0;                 // rad
    bool valid = false;                   // wr above the surface
  };
  static Orientation orientation(const Vec3& wr);

  // wi as a pdf query needs it, relative to an orientation: its cell is
  // found from these in every table.
  struct Incident {
    Vec3 wi;
    double sin2_theta = 0.0;     // sin^2 theta_i
    double minus_cos_dphi = -1.0;  // -cos of the relative azimuth |phi_r - phi_i|
  };
  static Incident incident(const Orientation& o, const Vec3& wi);

  // What every query at one receiver direction shares: its orientation, and
  // this table's rows there. A caller with several queries at one wr (a
  // sample and the pdfs that weigh it) prepares it once for all of them.
  struct Receiver : Orientation {
    RowMix mix{0, 0, 0.0, 0.0, 0.0};
    bool samplable = false;  // valid, and a row of the mix has residual mass
    Double2 cos_phi2{1.0, 1.0}, sin_phi2{-0.0, 0.0};  // splat(cos_phi) and signed_sin(sin_phi)
    // Of the first and second row (i0, i1), indexed by which one u[0] picks:
    // where the rest of u[0] picks the sign of dphi (positive below it: below
    // w0 / 2 in the first row's share [0, w0), below w0 + w1 / 2 in the
    // second's), the row, and its alias words, so that a sample reaches them
    // without going through the row index or a select.
    std::array<double, 2> sign_split{};
    std::array<uint32_t, 2> row_of{};
    std::array<const uint64_t*, 2> words{};
    // The two rows' PMFs (of rows i0 and i1), which the mixture pdf reads both of.
    const double* pmf0 = nullptr;
    const double* pmf1 = nullptr;
  };
  Receiver receiver(const Orientation& o) const;
  Receiver receiver(const Vec3& wr) const;

  // Stochastic linear interpolation between the two nearest theta_r rows (u[0],
  // which also picks the sign of dphi), an alias pick of a cell (u[1]), a
  // position inside it uniform in projected solid angle (u[2], u[3]): the
  // direction and the mixture pdf over both rows.
  SampledDirection sample_direction(const Receiver& r, const std::array<double, 4>& u) const {
    return sample_direction_with(r, u, alias_pick());
  }
  // The same with the table's BRDF at the sampled direction.
  DirectionSample sample(const Receiver& r, const std::array<double, 4>& u) const { return sample_with(r, u, alias_pick()); }
  DirectionSample sample(const Vec3& wr, const std::array<double, 4>& u) const {
    return sample(receiver(wr), u);
  }
  // sample_direction() and sample() with another way of picking a cell of a
  // row by its PMF: pick(row, u1) -> cell index, row as a ChosenRow.
  // Benchmarks compare the alias maps with a CDF search through these;
  // everything else is the same code.
  struct ChosenRow {
    int index;
    const uint64_t* words;  // its alias map's words
  };
  template <class Pick>
  SampledDirection sample_direction_with(const Receiver& r, const std::array<double, 4>& u, Pick pick) const {
    return draw<false>(r, u, pick, nullptr);
  }
  template <class Pick>
  DirectionSample sample_with(const Receiver& r, const std::array<double, 4>& u, Pick pick) const {
    TableCoords at{};
    const SampledDirection d = draw<true>(r, u, pick, &at);
    return {d.wi, d.valid ? table_->lookup(at) : 0.0, d.pdf, d.valid};
  }

  // The density sample() has at wi given wr (1/sr).
  double pdf(const Receiver& r, const Incident& wi) const;
  double pdf(const Receiver& r, const Vec3& wi) const { return pdf(r, incident(r, wi)); }
  double pdf(const Vec3& wr, const Vec3& wi) const { return pdf(receiver(wr), wi); }

  // The albedo of row i's residual as the lookup interpolates it (what the map sums).
  double row_residual_albedo(int i) const { return 2.0 * rows_[i].total(); }
  bool row_empty(int i) const { return rows_[i].empty(); }
  int empty_rows() const;

  RowMix row_mix(const Vec3& wr) const { return receiver(wr).mix; }
  double residual_albedo(const RowMix& mix) const {
    return mix.w0 * row_residual_albedo(mix.i0) + mix.w1 * row_residual_albedo(mix.i1);
  }

  // What this sampler holds, from its arrays' sizes: bytes_for() before one is built.
  size_t bytes() const;
  // What the sampler of a table of resolution r holds: its alias maps (a
  // word and a PMF entry a cell), what it keeps of each theta_i column (its
  // Column, cell edge and area) and of each |dphi| edge (its two turns).
  static size_t bytes_for(const Resolution& r) {
    return r.cells() * (sizeof(uint64_t) + sizeof(double)) +
           static_cast<size_t>(r.n) * (sizeof(Column) + 2 * sizeof(double)) + sizeof(double) +
           2 * static_cast<size_t>(r.r) * sizeof(EdgeTurn);
  }

 private:
  struct AliasPick {
    const AliasMap::Layout* cells;
    uint32_t operator()(ChosenRow row, double u1) const { return cells->pick(row.words, cells->slot(u1)); }
  };
  AliasPick alias_pick() const { return {&cells_}; }
  // The sampling itself; with kCoords, also where (wr, wi) falls on the
  // table's grid (*at), which only a lookup of the value needs.
  template <bool kCoords, class Pick>
  SampledDirection draw(const Receiver& r, const std::array<double, 4>& u, Pick pick, TableCoords* at) const;
  void init_geometry();
  struct Cell {
    int j, index;  // theta_i column, and the cell's index in its row's map
  };
  Cell cell_of(const Incident& wi) const;
  void self_check() const;

  const BrdfTable* table_;
  std::vector<AliasMap> rows_;
  AliasMap::Layout cells_;  // every row's: N x R cells
  // What sample() needs of a theta_i column of cells, together in memory.
  struct Column {
    double sin2_lo, sin2_width;  // sin^2 theta_i at the lower edge, and across the cell
    double cos2_lo;              // cos^2 theta_i at the lower edge
    SinCos lower;                // of theta_i at the lower edge
    double inv_two_area;         // 1 / (2 A_cell): pdf / cos theta_i over the cell's probability, 1/sr
  };
  std::vector<Column> columns_;               // n
  std::vector<double> sin2_edges_;            // sin^2 of theta_i cell edges, n + 1
  // The turn by -|dphi| and by +|dphi| at each cell's lower edge (at 2 k and
  // 2 k + 1): its splat(cos) and signed_sin(sin) (double2.h), 2 r of them.
  struct EdgeTurn {
    Double2 cos, sin;
  };
  std::vector<EdgeTurn> phi_turns_;
  std::array<double, 2> signed_d_phi_;  // -d_phi_rad_, d_phi_rad_
  IntervalIndex theta_cells_;                 // theta_i cell of sin^2 theta_i
  IntervalIndex phi_cells_;                   // |dphi| cell of -cos dphi
  std::vector<double> proj_area_;             // A_cell for one sign of dphi, per theta_i cell
  double d_theta_rad_, theta_cells_per_rad_, d_phi_rad_;
  double rows_per_rad_;  // theta_r rows a radian: m / (pi / 2)
  // cell / r as (cell * r_reciprocal_) >> kReciprocalShift, without a
  // division: exact while n * r * r < 2^40, which init_geometry() checks.
  static constexpr int kReciprocalShift = 40;
  uint64_t r_reciprocal_;
  int r_;  // |dphi| cells, the table's r
  bool small_theta_cells_;  // within small_asin's range
  // How sin and cos of an azimuth inside a cell are computed: by the shortest
  // series exact on the cell's width (small_angle.h), or the library's.
  enum class PhiSeries { tiny, small, library } phi_series_;
};

template <bool kCoords, class Pick>
SampledDirection TableSampler::draw(const Receiver& rc, const std::array<double, 4>& u, Pick pick, TableCoords* at) const {
  SampledDirection s;
  const RowMix& mix = rc.mix;
  if (!rc.samplable) return s;
  // Row, then the sign of dphi from the rest of u[0] within the row's share,
  // without dividing and without a branch on either coin flip.
  const size_t second = !(u[0] < mix.w0);
  const ChosenRow row{static_cast<int>(rc.row_of[second]), rc.words[second]};
  const bool negative = !(u[0] < rc.sign_split[second]);
  const uint32_t cell = pick(row, u[1]);
  const int j = static_cast<int>((cell * r_reciprocal_) >> kReciprocalShift), k = static_cast<int>(cell) - j * r_;
  const Column& col = columns_[j];
  // Uniform in projected solid angle inside the cell: sin^2 theta uniform
  // (and cos^2 theta with it, each from its own edge values so neither
  // square root waits for the other or loses digits to 1 - x).
  const double step = u[2] * col.sin2_width;
  // cos_t is 0 only at the horizon (the last column's top edge), where the
  // pdf below is 0 and the sample invalid: no early exit, so that both
  // square roots issue together.
  const double sin_t = std::sqrt(col.sin2_lo + step), cos_t = std::sqrt(std::max(0.0, col.cos2_lo - step));
  // phi_i = phi_r - sign dphi, dphi = (k + u[3]) d_phi: the receiver's
  // azimuth turned by the cell's edge, then by the angle inside the cell, each
  // with the sign -sign (the edge's turn from phi_turns_, the angle's series
  // odd in it, exactly).
  const double in_cell = u[3] * signed_d_phi_[negative];  // rad
  const Double2 a = phi_series_ == PhiSeries::tiny    ? tiny_turn(in_cell)
                    : phi_series_ == PhiSeries::small ? small_turn(in_cell)
                                                      : Double2{std::cos(in_cell), std::sin(in_cell)};
  const EdgeTurn& edge = phi_turns_[2 * k + negative];
  const Double2 turned = a * edge.cos + swapped(a) * edge.sin;  // by -sign dphi
  const Double2 xy = (turned * rc.cos_phi2 + swapped(turned) * rc.sin_phi2) * splat(sin_t);
  s.wi = {xy[0], xy[1], cos_t};
  s.pdf = cos_t * col.inv_two_area * (mix.w0 * rc.pmf0[cell] + mix.w1 * rc.pmf1[cell]);
  if constexpr (kCoords) {
    // theta_i's offset from the cell's lower edge, rad.
    const double offset = small_theta_cells_ ? small_asin(sin_t * col.lower.cos - cos_t * col.lower.sin)
                                             : std::atan2(sin_t, cos_t) - j * d_theta_rad_;
    *at = {mix.row, j + offset * theta_cells_per_rad_ - 0.5, k + u[3] - 0.5};
  }
  s.valid = s.pdf > 0.0;
  return s;
}

}  // namespace nefbm
