#pragma once
// Importance sampling of a table's specular residual, as the paper does: one
// alias map per theta_r row over its cells, N theta_i cells by the R - 1
// intervals between the table's azimuth nodes (one when R = 1), and a
// direction uniform in projected solid angle inside the picked cell. A cell
// weighs the residual as lookup() interpolates it, integrated over the cell's
// projected solid angle, so that the edge of a lobe narrower than a cell,
// which lookup() spreads into cells whose centres hold 0, is sampled too.
//
// Densities are per unit solid angle of wi (1/sr), cosine not included; a pdf
// of 0 (or valid == false) means the sampler cannot produce that direction.

#include <array>
#include <stdexcept>
#include <vector>

#include "numeric/interval_index.h"
#include "sampling/alias_map.h"
#include "sampling/sampled_direction.h"
#include "tables/brdf_table.h"

namespace nefbm {

// A failed self-check: the artifact is unusable and must not be used.
struct SamplerCheckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TableSampler {
 public:
  // Builds and self-checks the alias maps (each reconstructs the weights' PMF
  // to 1e-12 and the pdf integrates to 1 over the hemisphere at every row);
  // SamplerCheckError if a check fails.
  explicit TableSampler(const BrdfTable& table);
  // From alias maps read back from a cache file; checked the same way.
  TableSampler(const BrdfTable& table, std::vector<AliasMap> rows);

  // The receiver direction wr's azimuth and polar angle, which every table
  // reads the same way whatever its resolution (a material of three channels
  // computes it once for all three).
  struct Orientation {
    Vec3 wr;
    double cos_phi = 1.0, sin_phi = 0.0;  // of wr's azimuth (taken as 0 on the normal)
    double theta_r = 0.0;                 // rad
    bool valid = false;                   // wr above the surface
  };
  static Orientation orientation(const Vec3& wr);

  // The two theta_r rows around wr and their weights (stochastic linear
  // interpolation between them), renormalized over rows with residual mass:
  // both weights 0 when neither has any.
  struct RowMix {
    int i0 = 0, i1 = 0;
    double w0 = 0.0, w1 = 0.0;
    double row = 0.0;  // continuous row coordinate, as lookup() reads theta_r
  };
  struct Receiver {
    Orientation o;
    RowMix mix;
    bool samplable = false;  // wr above the surface and a row of the mix has residual mass
  };
  Receiver receiver(const Orientation& o) const;
  Receiver receiver(const Vec3& wr) const { return receiver(orientation(wr)); }

  // u[0] picks the row (and, with what is left of it, the sign of dphi),
  // u[1] the cell by its row's alias map, u[2] and u[3] the point inside it.
  // The direction and the mixture pdf over both rows.
  SampledDirection sample(const Receiver& r, const std::array<double, 4>& u) const;
  // wi as its cell is found by every table at one receiver direction: a
  // material of three channels computes it once for all three (with wo's
  // polar angle taken from its orientation: 0.944 -> 0.957 of the old tree's
  // samples a second on vases, measured as for numeric/warp.h's turn()).
  struct Incident {
    Vec3 wi;
    double sin2_theta = 0.0;       // sin^2 theta_i
    double minus_cos_dphi = -1.0;  // -cos of the relative azimuth |phi_r - phi_i|
  };
  static Incident incident(const Orientation& o, const Vec3& wi);
  // The density sample() has at wi given the receiver, 1/sr.
  double pdf(const Receiver& r, const Incident& wi) const;
  double pdf(const Receiver& r, const Vec3& wi) const { return pdf(r, incident(r.o, wi)); }

  const BrdfTable& table() const { return *table_; }
  const std::vector<AliasMap>& rows() const { return rows_; }
  // The albedo of row i's residual as lookup() interpolates it (what its map sums).
  double row_residual_albedo(int i) const { return 2.0 * rows_[i].total(); }
  double residual_albedo(const RowMix& mix) const {
    return mix.w0 * row_residual_albedo(mix.i0) + mix.w1 * row_residual_albedo(mix.i1);
  }
  int empty_rows() const;

  // A row's |dphi| cells: the intervals between the table's azimuth nodes.
  static int phi_cells(int r) { return r > 1 ? r - 1 : 1; }
  static size_t row_cells(const Resolution& r) { return static_cast<size_t>(r.n) * phi_cells(r.r); }
  // What this sampler holds, from its arrays' sizes; bytes_for() the same
  // before one is built: the alias maps, per theta_i column its edge and
  // width, and per |dphi| cell its edge and width.
  size_t bytes() const;
  static size_t bytes_for(const Resolution& r) {
    return static_cast<size_t>(r.m) * row_cells(r) * (sizeof(AliasMap::Bin) + sizeof(double)) +
           static_cast<size_t>(r.n) * sizeof(Column) + (2 * static_cast<size_t>(phi_cells(r.r)) + 1) * sizeof(double);
  }

 private:
  // What sample() and pdf() need of a theta_i column of cells.
  struct Column {
    double sin2_lo, sin2_width;  // sin^2 theta_i at the lower edge, and across the cell
    double cos2_lo;              // cos^2 theta_i at the lower edge (1 - sin2_lo would lose digits near grazing)
    double inv_sin2_width;       // 1 / sin2_width
  };
  // 1 / (2 A_cell), A_cell = sin2_width d_phi / 2 the projected solid angle of
  // cell (column j, |dphi| cell c) for one sign of dphi, 1/sr.
  double inv_two_area(int j, int c) const { return columns_[j].inv_sin2_width * inv_phi_width_[c]; }
  void init_geometry();
  int cell_of(const Orientation& o, const Vec3& wi, int& column) const;
  void self_check() const;

  const BrdfTable* table_;
  std::vector<AliasMap> rows_;  // m maps of n x r cells, index j r + k
  std::vector<Column> columns_;  // n
  IntervalIndex theta_cells_;    // theta_i cell of sin^2 theta_i
  IntervalIndex phi_cells_;      // |dphi| cell of -cos dphi
  int phi_count_ = 1;                   // |dphi| cells a row
  std::vector<double> phi_edge_turns_;  // phi_count_ + 1 cell edges, in turns (2 pi rad)
  std::vector<double> inv_phi_width_;   // 1 / width of each |dphi| cell, 1/rad
};

}  // namespace nefbm
