#pragma once
// A material's DHR against wavelength, as the paper's Fig. 3 shows it for Red
// Dirt: the DHR spectrum, its value at each reference wavelength, the model's
// own DHR A_j there (what eq. 11 divides by), and the channels' bands.

#include <string>
#include <vector>

#include "reports/xy_plot.h"

namespace nefbm {

class Material;
struct Channel;

// The plot, titled with `name` and the material's name. Series, in order:
// the DHR spectrum rho_d (a line through its samples), or a legend key saying
// the material gives none; A_j at each reference (points); and, with a
// spectrum, rho_d at each reference wavelength (points).
// Each channel is a band from its weight's first sample to its last.
// Wavelength in micrometres, DHR dimensionless, y from 0.
Plot dhr_spectrum_plot(const Material& m, const std::string& name, const std::vector<Channel>& channels);

}  // namespace nefbm
