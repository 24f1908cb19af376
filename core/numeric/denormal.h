#pragma once
// Values below the smallest normal double (2.2e-308), such as a narrow
// Gaussian lobe's far tail, taken as 0: a denormal keeps fewer than 53 bits,
// its reciprocal overflows, and it is slow on most hardware.

#include <cfloat>
#include <cmath>

namespace nefbm {

inline double flush_denormal(double v) { return std::fabs(v) < DBL_MIN ? 0.0 : v; }

}  // namespace nefbm
