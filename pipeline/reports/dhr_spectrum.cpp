#include "reports/dhr_spectrum.h"

#include <algorithm>
#include <cmath>

#include "model/material.h"
#include "text_format.h"

namespace nefbm {

namespace {

// The energy report's colours: R vermillion, G bluish green, B blue; others grey.
int channel_colour(const std::string& name) { return name == "R" ? 1 : name == "G" ? 2 : name == "B" ? 0 : 7; }

}  // namespace

Plot dhr_spectrum_plot(const Material& m, const std::string& name, const std::vector<Channel>& channels) {
  Plot p;
  p.title = name + " " + m.info().name + (m.dhr() ? ": DHR spectrum" : ": no DHR spectrum");
  p.x = {"wavelength (um)", Scale::linear, std::nullopt, 0.0};
  double top = 0.0;
  Series spectrum{format("DHR spectrum, theta_i = %g deg", m.dhr_incidence_deg()), {}, {}, Marks::line, Dash::solid,
                  kBlack, {}, {}};
  Series at_references{"DHR at the reference wavelengths", {}, {}, Marks::points, Dash::solid, 3, {}, {}};
  if (m.dhr()) {
    for (const auto& [lambda, value] : m.dhr()->samples()) {
      spectrum.x.push_back(lambda), spectrum.y.push_back(value);
      top = std::max(top, value);
    }
    for (const Reference& r : m.references())
      at_references.x.push_back(r.wavelength_um()), at_references.y.push_back((*m.dhr())(r.wavelength_um()));
  } else {
    spectrum = {"no DHR spectrum given", {}, {}, Marks::line, Dash::dotted, 7, {}, {}};
  }
  Series model{format("model's own DHR A_j, theta_i = %g deg", m.dhr_incidence_deg()), {}, {}, Marks::points,
               Dash::solid, 4, {}, {}};
  for (size_t j = 0; j < m.references().size(); ++j) {
    model.x.push_back(m.references()[j].wavelength_um());
    model.y.push_back(m.reference_dhr()[j]);
    if (std::isfinite(model.y.back())) top = std::max(top, model.y.back());
  }
  // The spectrum's points drawn last: a fitted material's A_j lies under them.
  p.series.push_back(std::move(spectrum));
  p.series.push_back(std::move(model));
  if (m.dhr()) p.series.push_back(std::move(at_references));
  // From 0 to a tenth at least 0.05 above the largest value, room for the
  // bands' labels, so a dark material's spectrum is not flattened against an axis up to 1.
  const double hi = (std::floor((top + 0.05) * 10.0) + 1.0) / 10.0;
  p.y = {"DHR (dimensionless)", Scale::linear, std::pair{0.0, hi}, 0.0};
  for (const Channel& ch : channels)
    if (!ch.weight.empty()) p.bands.push_back({ch.weight.front(), ch.weight.back(), ch.name, channel_colour(ch.name)});
  return p;
}

}  // namespace nefbm
