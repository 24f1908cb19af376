#include "tables/table_error.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "numeric/random.h"
#include "numeric/warp.h"

namespace nefbm {

TableError measure_table_error(const Material& m, const ReferenceWeights& w, const BrdfTable& t, int points,
                               uint64_t seed) {
  Rng rng(seed, 0x7ab1e);
  double num = 0.0, den = 0.0, num85 = 0.0, den85 = 0.0;
  const double cos85 = cos_deg(85.0);
  TableError e;
  for (int p = 0; p < points; ++p) {
    const Vec3 wi = sample_cosine(rng.uniform(), rng.uniform());
    const Vec3 wr = sample_cosine(rng.uniform(), rng.uniform());
    if (!(wi.z > 0.0) || !(wr.z > 0.0)) continue;
    const double model = m.eval(w, BrdfGeometry::from_directions(wi, wr)).total();
    const double table = t.lookup(BrdfTable::coords(wr, wi, t.resolution()));
    num += (table - model) * (table - model);
    den += model * model;
    const double rel = model > 0.0 ? std::fabs(table - model) / model : 0.0;
    e.max_rel = std::max(e.max_rel, rel);
    if (wi.z >= cos85 && wr.z >= cos85) {
      num85 += (table - model) * (table - model);
      den85 += model * model;
      e.max_rel_85 = std::max(e.max_rel_85, rel);
    }
    ++e.points;
  }
  e.l2_rel = den > 0.0 ? std::sqrt(num / den) : 0.0;
  e.l2_rel_85 = den85 > 0.0 ? std::sqrt(num85 / den85) : 0.0;
  return e;
}

double diffuse_share(const BrdfTable& t) {
  const Resolution& res = t.resolution();
  double diffuse = 0.0, total = 0.0;
  for (int i = 0; i < res.m; ++i) {
    const double s0 = sin_deg(i * 90.0 / res.m), s1 = sin_deg((i + 1) * 90.0 / res.m);
    const double row_w = s1 * s1 - s0 * s0;  // projected measure of the row
    for (int j = 0; j < res.n; ++j) {
      const double a0 = sin_deg(j * 90.0 / res.n), a1 = sin_deg((j + 1) * 90.0 / res.n);
      const double cell_w = row_w * (a1 * a1 - a0 * a0);
      for (int k = 0; k < res.r; ++k) {
        diffuse += cell_w * t.rho_d(i);
        total += cell_w * t.value(i, j, k);
      }
    }
  }
  return total > 0.0 ? diffuse / total : 0.0;
}

double max_albedo_error(const Material& m, const ReferenceWeights& w, const BrdfTable& t, double max_theta_deg) {
  std::vector<double> angles;
  for (double a = 0.0; a < max_theta_deg; a += 5.0) angles.push_back(a);
  angles.push_back(max_theta_deg);
  double worst = 0.0;
  for (double a : angles) {
    const double model = m.albedo(w, Degrees(a)).total();
    if (model > 0.0) worst = std::max(worst, std::abs(table_albedo(t, a) - model) / model);
  }
  return worst;
}

}  // namespace nefbm
