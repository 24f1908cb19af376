#include "model/material.h"

#include <algorithm>
#include <stdexcept>

#include "model/albedo.h"
#include "util/number_text.h"

namespace nefbm {

const std::vector<std::string>& nef_categories() {
  static const std::vector<std::string> c{"asphalt", "brick", "camouflage", "composite",
                                          "concrete", "fabric", "water", "metal",
                                          "paint", "rubber", "soil", "wood"};
  return c;
}

ReferenceDhrTooSmall::ReferenceDhrTooSmall(size_t j, double a)
    : std::invalid_argument("the model's DHR at this reference is " + shortest_text(a) + ", below " +
                            shortest_text(MaterialBounds::min_reference_dhr) +
                            ": too small for the DHR spectrum to scale it"),
      index(j) {}

Material::Material(MaterialInfo info, std::vector<Reference> references,
                   std::optional<PiecewiseLinear> dhr, double dhr_incidence_deg)
    : info_(std::move(info)),
      references_(std::move(references)),
      dhr_(std::move(dhr)),
      dhr_incidence_deg_(dhr_incidence_deg) {
  if (references_.empty()) throw std::invalid_argument("a material needs at least one reference");
  reference_dhr_.reserve(references_.size());
  for (const Reference& r : references_)
    reference_dhr_.push_back(directional_albedo(r, Degrees(dhr_incidence_deg_)).total());
  if (dhr_)
    for (size_t j = 0; j < reference_dhr_.size(); ++j)
      if (!(reference_dhr_[j] >= MaterialBounds::min_reference_dhr))
        throw ReferenceDhrTooSmall(j, reference_dhr_[j]);
}

ReferenceWeights Material::weights_at(double lambda) const {
  const size_t n = references_.size();
  ReferenceWeights w{std::vector<double>(n, 0.0)};
  size_t j = 0;  // the bracketing pair is (j, j + 1), or j alone at the ends
  if (lambda <= references_.front().wavelength_um()) {
    w.c[0] = 1.0;
  } else if (lambda >= references_.back().wavelength_um()) {
    j = n - 1;
    w.c[j] = 1.0;
  } else {
    while (references_[j + 1].wavelength_um() < lambda) ++j;
    const double l0 = references_[j].wavelength_um(), l1 = references_[j + 1].wavelength_um();
    w.c[j] = (l1 - lambda) / (l1 - l0);
    w.c[j + 1] = (lambda - l0) / (l1 - l0);
  }
  if (dhr_) {
    const double d = (*dhr_)(lambda);
    for (size_t i = 0; i < n; ++i)
      if (w.c[i] != 0.0) w.c[i] *= d / reference_dhr_[i];
  }
  return w;
}

ReferenceWeights Material::weights_for(const Channel& channel) const {
  const PiecewiseLinear& wc = channel.weight;
  const double lo = wc.front(), hi = wc.back();
  std::vector<double> breaks{lo, hi};
  auto add = [&](double x) {
    if (x > lo && x < hi) breaks.push_back(x);
  };
  for (const auto& [x, y] : wc.samples()) add(x);
  for (const Reference& r : references_) add(r.wavelength_um());
  if (dhr_)
    for (const auto& [x, y] : dhr_->samples()) add(x);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  const size_t n = references_.size();
  ReferenceWeights num{std::vector<double>(n, 0.0)};
  double den = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1], m = 0.5 * (a + b), h = b - a;
    // Inside a piece every factor is linear; evaluate the weight from the
    // inside so that a box channel's jump at its ends is not sampled across.
    const double wa = wc(a), wm = wc(m), wb = wc(b);
    den += 0.5 * h * (wa + wb);
    const ReferenceWeights ca = weights_at(a), cm = weights_at(m), cb = weights_at(b);
    for (size_t j = 0; j < n; ++j)
      num.c[j] += h / 6.0 * (wa * ca.c[j] + 4.0 * wm * cm.c[j] + wb * cb.c[j]);
  }
  if (!(den > 0.0))
    throw std::invalid_argument("channel " + channel.name + " has zero total weight");
  for (double& c : num.c) c /= den;
  return num;
}

BrdfTerms Material::eval(const ReferenceWeights& w, const BrdfGeometry& g) const {
  BrdfTerms t;
  if (!g.valid) return t;
  for (size_t j = 0; j < references_.size(); ++j)
    if (w.c[j] != 0.0) t.add_scaled(references_[j].eval(g), w.c[j]);
  return t.flush_denormals();
}

BrdfTerms Material::albedo(const ReferenceWeights& w, Degrees theta_i) const {
  BrdfTerms t;
  for (size_t j = 0; j < references_.size(); ++j)
    if (w.c[j] != 0.0) t.add_scaled(directional_albedo(references_[j], theta_i), w.c[j]);
  return t.flush_denormals();
}

}  // namespace nefbm
