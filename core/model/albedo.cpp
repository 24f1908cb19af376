#include "model/albedo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/reference.h"
#include "numeric/quadrature.h"

namespace nefbm {

// How the first-surface integral is made accurate for narrow lobes and grazing
// incidence:
//
// 1. It is taken over the half vector h instead of wr (dw_r = 4 cos beta dw_h).
//    The lobe of f0 is then centred at theta_h = 0 for every theta_i, and the
//    factor 1/cos theta_r of eq. 10 cancels against the cosine of the albedo.
// 2. The horizon (wr.z > 0) is an exact bound, not a discontinuity inside the
//    integrand: for theta_h <= (90 - theta_i)/2 every azimuth of h is valid,
//    beyond it |phi_h| < acos(-cot theta_i cot 2 theta_h), and nothing is valid
//    past theta_h = (90 + theta_i)/2. Both angles are breakpoints, and so is
//    theta_h = theta_i, where h meets wi and SO has its cusp in beta.
// 3. For the gaussian and cauchy forms the radial variable is the slope
//    distribution's own CDF v, so the lobe, however narrow (s = 0.005), spans
//    the whole unit interval; v = 1 - (1 - u)^2 then removes the 1/sqrt(1 - v)
//    endpoint growth of the cauchy tail. The table form integrates over theta_h
//    with the table's angles as breakpoints.
// 4. The remaining integrand, R(beta)/R(0) SO cos beta, is smooth on every
//    piece; adaptive Gauss-Kronrod (7-15) is asked for 1e-8 (inner, azimuth)
//    and 1e-7 (outer) relative, far inside the promised 1e-4; the tests pin
//    it to an independent quadrature over wr to 1e-6 (1e-5 for s = 0.005 at
//    89 deg).
// The Lambertian and volumetric terms are integrated over mu_r = cos theta_r;
// mu_i is a breakpoint because 1/(mu_i + mu_r) bends there at grazing.
namespace {

constexpr double kInnerTol = 1e-8;
constexpr double kOuterTol = 1e-7;

// The outer integrands have square-root kinks where the azimuth range starts to
// shrink and where it closes (phi_max ~ sqrt of the distance to either bound).
// x = a + (b - a)(1 - cos(pi t))/2 on each piece turns both ends into smooth
// points, so Gauss-Kronrod converges geometrically instead of by bisection.
// All pieces go into one adaptive run (piece i is t in [i, i + 1]) so that the
// tolerance is relative to the whole integral, not to a piece that holds
// almost nothing.
template <class F>
double integrate_pieces_smoothed(F&& f, std::vector<double> breaks, double tol) {
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const size_t pieces = breaks.size() - 1;
  auto g = [&](double t) {
    const size_t i = std::min(static_cast<size_t>(t), pieces - 1);
    const double a = breaks[i], b = breaks[i + 1], u = t - static_cast<double>(i);
    const double x = a + 0.5 * (b - a) * (1.0 - std::cos(kPi * u));
    return f(x) * 0.5 * (b - a) * kPi * std::sin(kPi * u);
  };
  std::vector<double> ts(pieces + 1);
  for (size_t i = 0; i <= pieces; ++i) ts[i] = static_cast<double>(i);
  return integrate(g, ts, tol).value;
}

struct HalfVectorDomain {
  double cos_i, sin_i;
  double theta_i_deg;    // h = wi here: SO's cusp at beta = 0
  double theta_b_deg;    // below: every azimuth valid
  double theta_max_deg;  // above: none valid

  explicit HalfVectorDomain(double theta_i) {
    const SinCos t = sincos_deg(theta_i);
    cos_i = t.cos;
    sin_i = t.sin;
    theta_i_deg = theta_i;
    theta_b_deg = 0.5 * (90.0 - theta_i);
    theta_max_deg = 0.5 * (90.0 + theta_i);
  }

  // Largest valid |phi_h| (radians) at theta_h.
  double phi_max(double theta_h_deg) const {
    if (theta_h_deg <= theta_b_deg) return kPi;
    if (theta_h_deg >= theta_max_deg) return 0.0;
    const SinCos d = sincos_deg(2.0 * theta_h_deg);
    const double x = -cos_i * d.cos / (sin_i * d.sin);
    return std::acos(std::clamp(x, -1.0, 1.0));
  }
};

// Integral over the valid azimuths of h at theta_h of R/R0 SO cos beta, d phi_h
// (both signs of phi_h: twice the integral over [0, phi_max]).
double azimuth_integral(const Reference& ref, const HalfVectorDomain& dom, double theta_h_deg,
                        double cos_h, double sin_h) {
  const double phi_max = dom.phi_max(theta_h_deg);
  if (phi_max <= 0.0) return 0.0;
  const Vec3 wi{dom.sin_i, 0.0, dom.cos_i};
  auto g = [&](double phi) {
    const Vec3 h{sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h};
    const BrdfGeometry geo = BrdfGeometry::from_half_vector(wi, h, Degrees(theta_h_deg));
    return ref.fresnel_so(geo) * geo.cos_beta;
  };
  // Near theta_h = theta_i, beta(phi) is a hyperbola of width ~ |theta_h -
  // theta_i| / sin theta_i around phi = 0, and SO bends with it: grade there.
  std::vector<double> breaks{0.0, phi_max};
  const double width = std::fabs(theta_h_deg - dom.theta_i_deg) * kRadPerDeg / std::max(dom.sin_i, 1e-3);
  for (double x = width; x > 0.0 && x < phi_max; x *= 4.0) breaks.push_back(x);
  std::sort(breaks.begin(), breaks.end());
  return 2.0 * integrate(g, breaks, kInnerTol).value;
}

double first_surface_parametric(const Reference& ref, const HalfVectorDomain& dom) {
  const FirstSurface& f0 = ref.params().first_surface;
  const double s = f0.s();
  const bool gaussian = f0.form() == FirstSurface::Form::gaussian;
  // u(r) and r(u), r = tan theta_h, such that the slope measure D cos dw_h is
  // 2 (1 - u) du dphi / (2 pi).
  // Cauchy: 1 - s / h with h = hypot(s, r), written as (r / h) (r / (h + s))
  // so that no digit is lost when r << s (1 - s / h is 0 from r < 1e-8 s on)
  // and nothing overflows when r >> s.
  auto u_of_r = [&](double r) {
    if (gaussian) return -std::expm1(-r * r / (2.0 * s * s));
    const double h = std::hypot(s, r);
    return std::isfinite(h) ? (r / h) * (r / (h + s)) : 1.0;
  };
  auto r_of_u = [&](double u) {
    return gaussian ? s * std::sqrt(-2.0 * std::log1p(-u)) : s * std::sqrt(u * (2.0 - u)) / (1.0 - u);
  };
  auto radial = [&](double u) {
    if (!(u < 1.0)) return 0.0;  // all of the lobe's mass lies below u = 1
    const double r = r_of_u(u);
    const double sec = std::hypot(1.0, r);  // 1 / cos theta_h
    const double theta_h = std::atan(r) * kDegPerRad;
    const double inner = azimuth_integral(ref, dom, theta_h, 1.0 / sec, r / sec);
    return 2.0 * (1.0 - u) * sec * inner;
  };
  const double u_b = u_of_r(std::tan(dom.theta_b_deg * kRadPerDeg));
  const double u_max = u_of_r(std::tan(dom.theta_max_deg * kRadPerDeg));
  const double u_retro = u_of_r(std::tan(dom.theta_i_deg * kRadPerDeg));
  const double integral = integrate_pieces_smoothed(radial, {0.0, u_b, u_retro, u_max}, kOuterTol);
  // a_fs = (B / cos theta_i) * integral of R/R0 SO (cos beta / cos theta_h) D cos theta_h dw_h.
  return f0.b() / dom.cos_i * integral / (2.0 * kPi);
}

double first_surface_table(const Reference& ref, const HalfVectorDomain& dom) {
  const FirstSurface& f0 = ref.params().first_surface;
  std::vector<double> breaks{0.0, dom.theta_b_deg, dom.theta_i_deg, dom.theta_max_deg};
  for (const auto& [angle, value] : f0.samples())
    if (angle > 0.0 && angle < dom.theta_max_deg) breaks.push_back(angle);
  auto polar = [&](double theta_h_deg) {
    const SinCos t = sincos_deg(theta_h_deg);
    const double f0c2 = f0.table_value(theta_h_deg) * t.cos * t.cos;
    if (f0c2 <= 0.0) return 0.0;
    return f0c2 * t.sin * azimuth_integral(ref, dom, theta_h_deg, t.cos, t.sin);
  };
  // a_fs = (4 / cos theta_i) * integral of R/R0 f0 cos^2 SO cos beta dw_h.
  return 4.0 / dom.cos_i * integrate_pieces_smoothed(polar, breaks, kOuterTol) * kRadPerDeg;
}

}  // namespace

BrdfTerms directional_albedo(const Reference& ref, Degrees theta_i) {
  BrdfTerms a;
  const double theta = std::fabs(theta_i.value);  // isotropic: the sign is only an azimuth
  const double mu_i = cos_deg(theta);
  if (!(mu_i > 0.0)) return a;
  const HalfVectorDomain dom(theta);
  a.first_surface = ref.params().first_surface.form() == FirstSurface::Form::table
                        ? first_surface_table(ref, dom)
                        : first_surface_parametric(ref, dom);
  const double rho_d = ref.params().rho_d, rho_v = ref.params().rho_v;
  a.diffuse = 2.0 * kPi * integrate([&](double mu) { return rho_d * mu; }, 0.0, 1.0, kOuterTol).value;
  auto vol = [&](double mu) { return 2.0 * rho_v * mu / (mu_i + mu); };
  a.volumetric = 2.0 * kPi * integrate(vol, {0.0, std::min(mu_i, 1.0), 1.0}, kOuterTol).value;
  return a;
}

}  // namespace nefbm
