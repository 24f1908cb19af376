#include "model/reference.h"

namespace nefbm {

Reference::Reference(ReferenceParams p)
    : p_(std::move(p)), fresnel_(p_.index), so_(p_.tau_deg, p_.omega_deg) {}

double Reference::fresnel_so(const BrdfGeometry& g) const {
  return fresnel_.ratio(g.cos_beta, g.sin2_beta) * so_(g.theta_n_deg, g.beta_deg);
}

BrdfTerms Reference::eval(const BrdfGeometry& g) const {
  BrdfTerms t;
  if (!g.valid) return t;
  const double f0c2 = p_.first_surface.f0_cos2(g.theta_n_deg, g.cos2_n, g.sin2_n);
  if (f0c2 > 0.0) t.first_surface = fresnel_so(g) * f0c2 / (g.cos_i * g.cos_r);
  t.diffuse = p_.rho_d;
  t.volumetric = 2.0 * p_.rho_v / (g.cos_i + g.cos_r);
  return t.flush_denormals();
}

}  // namespace nefbm
