#pragma once
// Exact Fresnel reflectance of an absorbing medium of complex index n - i k,
// light arriving from air (not Schlick's approximation).

namespace nefbm {

struct ComplexIndex {
  double n = 1.0;  // > 0
  double k = 0.0;  // >= 0
};

class Fresnel {
 public:
  explicit Fresnel(ComplexIndex index);

  // Unpolarized reflectance (Rs + Rp) / 2 at an incidence angle given by its
  // cosine and squared sine (cos >= 0). Dimensionless, in [0, 1].
  double reflectance(double cos_theta, double sin2_theta) const;

  // The two polarizations separately (s: perpendicular, p: parallel).
  struct Polarized { double rs, rp; };
  Polarized polarized(double cos_theta, double sin2_theta) const;

  // R(0) = ((n-1)^2 + k^2) / ((n+1)^2 + k^2); 0 within kMatchedIndex of n = 1, k = 0.
  double normal() const { return r0_; }
  ComplexIndex index() const { return index_; }

  // R(beta) / R(0), the first-surface factor of eq. 10. For an index within
  // kMatchedIndex of n = 1, k = 0, its limit (1 + cos^2 2b) / (2 cos^4 b).
  double ratio(double cos_beta, double sin2_beta) const;

  // |n - i k - 1| below which ratio() takes the index-matched limit. Its
  // relative error there is of order |N^2 - 1| / cos^2 beta < 1e-68 for every
  // cos beta >= 2.5e-16 (all angles below 90 deg), while the exact formulas
  // would need R(beta) and R(0), of order |N - 1|^2 < 1e-200, to stay normal
  // numbers: at n = 1 they underflow once k < 1.5e-154.
  static constexpr double kMatchedIndex = 1e-100;

 private:
  ComplexIndex index_;
  // Every quantity below is computed for the index multiplied by scale_, a
  // power of two (so exactly) that brings max(n, k) into [2, 4) when it is 4
  // or more, and 1 otherwise: n^2, k^2 and their products cannot overflow for
  // any finite index, and the results are those of the unscaled formulas.
  double scale_;
  double eps_minus_1_;  // (n^2 - k^2 - 1) scale^2, computed without cancellation at n = 1
  double four_n2k2_;    // 4 n^2 k^2 scale^4
  double r0_;
  double inv_r0_;
  bool index_matched_;
};

}  // namespace nefbm
