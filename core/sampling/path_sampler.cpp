#include "sampling/path_sampler.h"

namespace nefbm {

const char* sampler_name(SamplerKind k) { return k == SamplerKind::sobol ? "sobol" : "independent"; }

bool parse_sampler(const std::string& t, SamplerKind& out) {
  for (SamplerKind k : {SamplerKind::sobol, SamplerKind::independent})
    if (t == sampler_name(k)) {
      out = k;
      return true;
    }
  return false;
}

}  // namespace nefbm
