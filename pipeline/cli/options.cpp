// What several subcommands share: the spectral and resolution options, the
// shard counts, the run id and how numbers are read.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>

#include "commands.h"
#include "util/error.h"
#include "util/number_text.h"

namespace nefbm::cli {

namespace {

// A decimal integer with an optional sign, as a job spec reads it (a range
// check then says what is allowed), with its + and leading zeros dropped:
// CLI11 converts with base 0, which reads 010 as 8 and 0x10 as 16.
std::string as_decimal_integer(std::string& text) {
  if (text.size() > 1 && text[0] == '+' && text[1] >= '0' && text[1] <= '9') text.erase(0, 1);
  const size_t first = text.rfind('-', 0) == 0 ? 1 : 0;
  if (text.size() == first || text.find_first_not_of("0123456789", first) != std::string::npos)
    return "expected a decimal integer, as in a job spec; got '" + text + "'";
  const size_t zeros = std::min(text.find_first_not_of('0', first), text.size() - 1) - first;
  text.erase(first, zeros);
  return {};
}

// A number as a job spec reads it (util/number_text.h), handed on to CLI11
// as its exact hexadecimal text: CLI11 alone also takes C's hexadecimal
// floats (0x1p4 for 16), and reads decimals through long double, which can
// round twice and land an ulp away from the job spec's value.
std::string as_decimal_number(std::string& text) {
  const std::optional<double> v = parse_number(text);
  if (!v) return "expected a decimal number, as in a job spec; got '" + text + "'";
  if (std::isfinite(*v)) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a", *v);
    text = buf;
  }
  return {};
}

}  // namespace

void require_decimal_numbers(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    const std::string type = o->get_type_name();
    if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) o->transform(CLI::Validator(as_decimal_integer, ""));
    if (type.rfind("FLOAT", 0) == 0) o->transform(CLI::Validator(as_decimal_number, ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_decimal_numbers(*sub);
}

std::string timestamp_run_id() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::gmtime(&t));
  return buf;
}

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
