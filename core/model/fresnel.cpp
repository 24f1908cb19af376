#include "model/fresnel.h"

#include <algorithm>
#include <cmath>

namespace nefbm {

namespace {

// 2^(1 - e) for max(n, k) = m 2^e with m in [1, 2) and e >= 2, bringing
// max(n, k) into [2, 4) and staying a normal number (>= 2^-1022) for every
// finite index; 1 for max(n, k) < 4, where nothing can overflow.
double index_scale(ComplexIndex m) {
  const double big = std::max(m.n, m.k);
  return big >= 4.0 ? std::ldexp(1.0, 1 - std::ilogb(big)) : 1.0;
}

}  // namespace

Fresnel::Fresnel(ComplexIndex index)
    : index_(index),
      scale_(index_scale(index)),
      index_matched_(std::hypot(index.n - 1.0, index.k) < kMatchedIndex) {
  const double p = scale_, n = index.n * p, k = index.k * p;
  eps_minus_1_ = (n - p) * (n + p) - k * k;
  four_n2k2_ = 4.0 * n * n * k * k;
  // Within kMatchedIndex of n = 1 the model is the limit, and R(0) < 2.5e-201
  // is taken as 0 rather than left to underflow into a denormal.
  r0_ = index_matched_ ? 0.0 : ((n - p) * (n - p) + k * k) / ((n + p) * (n + p) + k * k);
  inv_r0_ = index_matched_ ? 0.0 : 1.0 / r0_;
}

// With N = n - i k and sqrt(N^2 - sin^2) = a - i b (Born and Wolf):
//   2 a^2 = S + X, 2 b^2 = S - X, X = n^2 - k^2 - sin^2, S = sqrt(X^2 + 4 n^2 k^2).
// Each of a^2, b^2 is formed from whichever side does not cancel, and a - cos
// as (a^2 - cos^2)/(a + cos) = (b^2 + n^2 - k^2 - 1)/(a + cos), so that a
// nearly index-matched medium keeps its digits. Then
//   Rs = ((a - cos)^2 + b^2) / ((a + cos)^2 + b^2)
//   Rp = Rs ((a cos - sin^2)^2 + b^2 cos^2) / ((a cos + sin^2)^2 + b^2 cos^2),
// the usual Rp multiplied through by cos^2, so no tan appears at grazing.
// With p = scale_, a, b and cos enter Rs as p a, p b, p cos, and Rp's factor,
// multiplied through by p^2, as (p a cos - p sin^2)^2 + (p b cos)^2: both are
// ratios of terms of one degree in p, so they equal the unscaled ones.
Fresnel::Polarized Fresnel::polarized(double c, double s2) const {
  const double cp = c * scale_;
  const double x = eps_minus_1_ + cp * cp;
  double a2, b2;
  if (four_n2k2_ == 0.0) {  // a dielectric: S = |X|
    a2 = x > 0.0 ? x : 0.0;
    b2 = x > 0.0 ? 0.0 : -x;
  } else {
    const double s = std::sqrt(x * x + four_n2k2_);
    if (x >= 0.0) {
      a2 = 0.5 * (s + x);
      b2 = 0.5 * four_n2k2_ / (s + x);
    } else {
      b2 = 0.5 * (s - x);
      a2 = 0.5 * four_n2k2_ / (s - x);
    }
  }
  const double a = std::sqrt(a2);
  const double a_minus_c = (a + cp) > 0.0 ? (b2 + eps_minus_1_) / (a + cp) : 0.0;
  const double num_s = a_minus_c * a_minus_c + b2;
  const double den_s = (a + cp) * (a + cp) + b2;
  const double rs = den_s > 0.0 ? num_s / den_s : 1.0;
  const double ac = a * c, s2p = s2 * scale_;
  const double num_p = (ac - s2p) * (ac - s2p) + b2 * c * c;
  const double den_p = (ac + s2p) * (ac + s2p) + b2 * c * c;
  return {rs, den_p > 0.0 ? rs * num_p / den_p : rs};
}

double Fresnel::reflectance(double c, double s2) const {
  const Polarized r = polarized(c, s2);
  return 0.5 * (r.rs + r.rp);
}

double Fresnel::ratio(double cos_beta, double sin2_beta) const {
  if (index_matched_) {
    const double c2 = cos_beta * cos_beta;
    if (c2 == 0.0) return 0.0;  // beta = 90 deg only where wi + wr vanishes: no first-surface term
    const double cos_2b = c2 - sin2_beta;
    return (1.0 + cos_2b * cos_2b) / (2.0 * c2 * c2);
  }
  return reflectance(cos_beta, sin2_beta) * inv_r0_;
}

}  // namespace nefbm
