#pragma once
// Synthetic goniometer measurements in the paper's in-plane protocol, from a
// known reference and with multiplicative noise: the input of the fit's
// round-trip tests.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "measurement_file.h"
#include "model/reference.h"
#include "util/number_text.h"

namespace nefbm::test {

// Near-zero-bistatic at a 6 deg bistatic angle (theta_N 0 to 78 deg), specular
// scans at theta_i 10..80 deg with theta_r within 5 deg of the mirror, and
// fixed-source scans (theta_i 0, 20, 40, 60) with the receiver across the plane.
inline std::vector<SignedGeometry> protocol_geometries() {
  std::vector<SignedGeometry> g;
  auto add = [&](double ti, double tr, double phi) { g.push_back({Degrees(ti), Degrees(tr), Degrees(phi)}); };
  for (double t = 0; t < 10; t += 0.5) add(t - 3, t + 3, 0);
  for (double t = 10; t < 80; t += 2) add(t - 3, t + 3, 0);
  for (double ti = 10; ti <= 80; ti += 10)
    for (double d : {-5.0, -4.0, -3.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0})
      if (ti + d < 89) add(ti, ti + d, 180);
  for (double ti : {0.0, 20.0, 40.0, 60.0})
    for (double tr = -80; tr <= 80; tr += 5) add(ti, std::fabs(tr), tr >= 0 ? 180 : 0);
  return g;
}

// Out-of-plane geometries: those of the paper's Tables 1 and 2 and a few more.
inline std::vector<SignedGeometry> out_of_plane_geometries() {
  std::vector<SignedGeometry> g;
  for (double ti : {-30.0, -45.0, -60.0})
    for (double phi : {45.0, 90.0, 135.0}) g.push_back({Degrees(ti), Degrees(45), Degrees(phi)});
  for (auto [ti, tr, phi] : std::vector<std::array<double, 3>>{
           {20, 30, 60}, {50, 40, 120}, {-10, 60, 30}, {70, 20, 100}, {30, 30, 170}, {40, 45, 160}})
    g.push_back({Degrees(ti), Degrees(tr), Degrees(phi)});
  return g;
}

// The rows as a measurement file's text: the reference's BRDF at each
// geometry, times 1 + noise * N(0, 1) from `seed`.
inline std::string protocol_csv(const Reference& ref, const std::vector<SignedGeometry>& geos, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::string csv = "wavelength_um,theta_i,theta_r,phi,brdf\n";
  for (const SignedGeometry& s : geos) {
    const double v = ref.eval(BrdfGeometry::from_directions(s.wi(), s.wr())).total() * (1.0 + noise * normal(rng));
    csv += shortest_text(ref.wavelength_um()) + "," + shortest_text(s.theta_i.value) + "," + shortest_text(s.theta_r.value) +
           "," + shortest_text(s.phi.value) + "," + shortest_text(v) + "\n";
  }
  return csv;
}

}  // namespace nefbm::test
