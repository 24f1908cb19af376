#pragma once
// A table resolution M x N x R: rows over theta_r, columns over theta_i, and
// relative azimuth |dphi| bins.

#include <optional>
#include <string>

namespace nefbm {

struct Resolution {
  int m = 40;  // theta_r cells over [0, 90) deg
  int n = 40;  // theta_i cells over [0, 90) deg
  int r = 80;  // |dphi| cells over [0, 180] deg

  size_t cells() const { return static_cast<size_t>(m) * n * r; }
  std::string str() const;  // "40x40x80"
  bool operator==(const Resolution&) const = default;
};

// The largest extent a resolution may have, wherever it is given (a job or
// the command line); the memory caps refuse what is too big as a whole.
inline constexpr int kMaxResolutionExtent = 4096;

// "MxNxR" with each extent in [1, kMaxResolutionExtent]; nullopt for anything else.
std::optional<Resolution> parse_resolution(const std::string& text);

}  // namespace nefbm
