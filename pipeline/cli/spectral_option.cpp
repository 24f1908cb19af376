#include <cmath>

#include "commands.h"
#include "util/error.h"

namespace nefbm::cli {

void SpectralOption::add_to(CLI::App& cmd) {
  auto* wl = cmd.add_option("--wavelength", wavelength_um, "Wavelength in micrometres (eq. 11)");
  auto* ch = cmd.add_option("--channel", channel, "RGB channel: R, G or B (spec section 4)");
  wl->excludes(ch);
  ch->excludes(wl);
}

Resolution parse_resolution_option(const std::string& text, const std::string& option) {
  if (auto r = parse_resolution(text)) return *r;
  throw InputError({"<command line>", 0, 0}, option,
                   "expected MxNxR with each extent in 1.." + std::to_string(kMaxResolutionExtent) +
                       ", e.g. 40x40x80; got '" + text + "'");
}

const Channel& channel_option(const std::string& name) {
  if (const Channel* c = find_default_channel(name)) return *c;
  throw InputError({"<command line>", 0, 0}, "--channel", "unknown channel '" + name + "' (R, G or B)");
}

ReferenceWeights SpectralOption::weights(const Material& m) const {
  if (wavelength_um) {
    if (!std::isfinite(*wavelength_um) || !(*wavelength_um > 0.0))
      throw InputError({"<command line>", 0, 0}, "--wavelength", "must be a positive number of micrometres");
    return m.weights_at(*wavelength_um);
  }
  if (channel.empty())
    throw InputError({"<command line>", 0, 0}, "--wavelength/--channel", "give one of --wavelength UM or --channel R|G|B");
  return m.weights_for(channel_option(channel));
}

}  // namespace nefbm::cli
