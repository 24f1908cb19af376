// The CSV files `nefbm fit` reads (pipeline/measurement_file.h): the input's
// first byte picks the reader (even: measured BRDF rows, odd: a DHR spectrum),
// the rest is the file's text. Refusal is an InputError; an accepted file must
// hold only the values the reader promises (finite, in range, wavelengths of a
// DHR file increasing).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.h"
#include "measurement_file.h"

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "nefbm-fuzz: accepted file breaks its contract: %s\n", what);
    std::abort();
  }
}

void check_rows(const nefbm::MeasurementFile& file) {
  for (const nefbm::MeasurementRow& row : file.rows) {
    require(std::isfinite(row.wavelength_um) && row.wavelength_um > 0, "wavelength");
    require(std::fabs(row.theta_i) <= 90 && std::fabs(row.theta_r) <= 90, "polar angles");
    require(std::isfinite(row.phi), "phi");
    require(std::isfinite(row.brdf) && row.brdf > 0, "a fitted row's brdf");
    require(std::isfinite(row.weight) && row.weight > 0, "weight");
    require(std::isfinite(row.sigma) && row.sigma >= 0, "sigma");
  }
  for (const nefbm::MeasurementRow& row : file.left_out) require(row.brdf <= 0, "a left-out row's brdf");
}

void check_dhr(const nefbm::DhrFile& file) {
  for (size_t i = 0; i < file.samples.size(); ++i) {
    const nefbm::DhrSample& s = file.samples[i];
    require(std::isfinite(s.wavelength_um) && s.wavelength_um > 0, "DHR wavelength");
    require(s.dhr >= 0 && s.dhr <= 1, "DHR value");
    if (i > 0) require(s.wavelength_um > file.samples[i - 1].wavelength_um, "DHR wavelengths increasing");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = nefbm_fuzz::bytes(data + 1, size - 1);
  return nefbm_fuzz::guarded([&] {
    if (data[0] % 2 == 0)
      check_rows(nefbm::parse_measurements(text, "fuzz/measurements.csv"));
    else
      check_dhr(nefbm::parse_dhr(text, "fuzz/dhr.csv"));
  });
}
