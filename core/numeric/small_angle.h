#pragma once
// sin, cos and asin of small angles by their Taylor series, for the sampler's
// hot path: inside one table cell an angle is at most pi/16 rad, where a few
// terms are as exact as the library (within 2 ulp of it, tested) without a
// library call. Estrin's scheme evaluates each series in powers of x^2 so the
// terms are computed side by side rather than in one long Horner chain.

#include <array>
#include <cmath>

#include "numeric/double2.h"
#include "numeric/vec3.h"
#include "util/angle.h"

namespace nefbm {

inline constexpr double kSmallAngleMax = kPi / 16;  // rad: the range the series below are exact on

// The rotation by |x| <= kSmallAngleMax, (cos x, sin x); odd in x exactly
// (the sine's lane is -1 times its value at -x, bit for bit, except that
// both x = +0 and x = -0 give a sine of +0). Truncation below
// 1e-18 relative (the first dropped terms are x^15 / 15! and x^16 / 16!).
// Both series at once, lane by lane: cos x = 1 + y P0 and sin x = x + x y P1,
// y = x^2, where sin's last coefficient pairs with a 0.
inline Double2 small_turn(double x) {
  const Double2 xx = splat(x), yy = xx * xx, y2 = yy * yy, y4 = y2 * y2;
  // cos: 1 - y/2! + y^2/4! - ... up to y^7 / 14!; sin: x (1 - y/3! + y^2/5! - ...) up to x y^6 / 13!
  const Double2 p01 = Double2{-1.0 / 2, -1.0 / 6} + yy * Double2{1.0 / 24, 1.0 / 120},
                p23 = Double2{-1.0 / 720, -1.0 / 5040} + yy * Double2{1.0 / 40320, 1.0 / 362880},
                p45 = Double2{-1.0 / 3628800, -1.0 / 39916800} + yy * Double2{1.0 / 479001600, 1.0 / 6227020800},
                p6 = Double2{-1.0 / 87178291200, 0.0};
  const Double2 p = (p01 + y2 * p23) + y4 * (p45 + y2 * p6);
  const Double2 v{1.0, x};
  return v + (yy * v) * p;  // (1 + y P0, x + y x P1)
}

// small_turn as (sin x, cos x), for turn_sincos.
inline SinCos small_sincos(double x) {
  const Double2 t = small_turn(x);
  return {t[1], t[0]};
}

inline constexpr double kTinyAngleMax = kPi / 64;  // rad: tiny_turn's range

// The rotation by |x| <= kTinyAngleMax (a table cell of 64 or more
// azimuths), odd in x exactly as small_turn, with half its terms. Truncation
// below 1e-16 relative (the first dropped terms are x^9 / 9! and x^10 / 10!:
// 4.4e-18 and 2.2e-20).
inline Double2 tiny_turn(double x) {
  const Double2 xx = splat(x), yy = xx * xx, y2 = yy * yy;
  const Double2 p = (Double2{-1.0 / 2, -1.0 / 6} + yy * Double2{1.0 / 24, 1.0 / 120}) +
                    y2 * (Double2{-1.0 / 720, -1.0 / 5040} + yy * Double2{1.0 / 40320, 0.0});
  const Double2 v{1.0, x};
  return v + (yy * v) * p;
}

// asin of |x| <= sin(kSmallAngleMax / 2). Truncation below 1e-18 relative
// (the first dropped term is (17!! / 16!!) x^17 / 17).
inline double small_asin(double x) {
  const double y = x * x, y2 = y * y, y4 = y2 * y2;
  // asin x = x (1 + y/6 + 3y^2/40 + 15y^3/336 + ...)
  const double a01 = 1.0 / 6 + y * (3.0 / 40), a23 = 15.0 / 336 + y * (105.0 / 3456),
               a45 = 945.0 / 42240 + y * (10395.0 / 599040), a6 = 135135.0 / 9676800;
  return x + x * y * ((a01 + y2 * a23) + y4 * (a45 + y2 * a6));
}

// The polar angle atan2(s, c) of a unit direction in the upper hemisphere,
// s = sin theta >= 0, c = cos theta >= 0, rad: the nearest of 33 anchor
// angles below 45 deg (from s) or above (from c), then small_asin of the sine
// of the rest, which stays below 0.05 rad. Within 4.5e-16 rad of atan2 for
// unit (s, c) (tested); for |(s, c)| = 1 + e the error grows by e times the rest. Not a number in,
// not a number out (as atan2).
inline double polar_angle(double s, double c) {
  struct Anchor {
    double angle, sin, cos;
  };
  constexpr int kAnchors = 32;
  static const std::array<Anchor, kAnchors + 1> below45 = [] {  // sin = b / 32
    std::array<Anchor, kAnchors + 1> a{};
    for (int b = 0; b <= kAnchors; ++b) {
      const double x = static_cast<double>(b) / kAnchors;
      a[b] = {std::asin(x), x, std::sqrt(1.0 - x * x)};
    }
    return a;
  }();
  // The anchor index, clamped to the table (not a number: the last) by
  // comparisons, not fmin, which is a library call on baseline x86-64.
  auto anchor = [](double x) -> const Anchor& {
    double t = x * kAnchors;
    if (!(t < kAnchors)) t = kAnchors;
    if (t < 0.0) t = 0.0;
    return below45[static_cast<int>(t)];
  };
  if (s <= c) {
    const Anchor& a = anchor(s);
    return a.angle + small_asin(s * a.cos - c * a.sin);
  }
  // Mirrored about 45 deg: theta = pi/2 - (the angle whose sine is c).
  const Anchor& a = anchor(c);
  return kPi / 2 - (a.angle + small_asin(c * a.cos - s * a.sin));
}

// The polar angle of any direction w with w.z >= 0 (rad), given
// sxy = sqrt(w.x^2 + w.y^2) where the caller has it already: polar_angle of
// the normalized sine and cosine; the normalization is skipped when |w| is 1
// to rounding, as it is for the renderer's directions.
inline double polar_angle(const Vec3& w, double sxy) {
  const double n2 = sxy * sxy + w.z * w.z;
  if (std::fabs(n2 - 1.0) <= 1e-14) return polar_angle(sxy, w.z);
  const double inv = 1.0 / std::sqrt(n2);
  return polar_angle(sxy * inv, w.z * inv);
}
inline double polar_angle(const Vec3& w) { return polar_angle(w, std::sqrt(w.x * w.x + w.y * w.y)); }

// sin and cos of the angle 2 pi u (rad) for a uniform number 0 <= u < 1: the
// nearest multiple of 2 pi / 64 below it from a table, rotated by small_sincos
// of the rest (< pi/32). No branch and no library call: the samplers' azimuths.
// Within 2.1e-16 of the exact sin and cos of 2 pi u (tested); the library's
// sin(2 * kPi * u) is off by up to 6.9e-16, from rounding its argument. u outside
// [0, 1), or not a number, gives the angle 0.
inline SinCos turn_sincos(double u) {
  constexpr int kAnchors = 64;
  static const std::array<SinCos, kAnchors> anchors = [] {  // 2 pi k / 64, rounded once
    // In long double: 2 * kPi * k / 64 in double is off by up to 4.4e-16 rad.
    const long double two_pi = 6.283185307179586476925286766559005768L;
    std::array<SinCos, kAnchors> a{};
    for (int k = 0; k < kAnchors; ++k)
      a[k] = {static_cast<double>(std::sin(two_pi * k / kAnchors)), static_cast<double>(std::cos(two_pi * k / kAnchors))};
    return a;
  }();
  // t = 64 u and its fractional part are exact.
  double t = u * kAnchors;
  if (!(t >= 0.0 && t < kAnchors)) t = 0.0;
  const int k = static_cast<int>(t);
  const SinCos a = anchors[k];
  const SinCos r = small_sincos((t - k) * (2 * kPi / kAnchors));
  return {a.sin * r.cos + a.cos * r.sin, a.cos * r.cos - a.sin * r.sin};
}

}  // namespace nefbm
