// Alias-map cache payloads: nefbm::parse_alias_maps on arbitrary bytes, read
// against a small table (extents 1..4 from the first three bytes, see
// fuzz_table.h; the rest is the payload). Maps it accepts go to a TableSampler
// as the cache does (its documented refusal is SamplerCheckError); a sampler
// that passes its self-check must then sample with finite values and pdfs.

#include <cmath>

#include "fuzz_support.h"
#include "fuzz_table.h"
#include "sampling/alias_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const nefbm::BrdfTable table = nefbm_fuzz::patterned_table(nefbm_fuzz::small_resolution(data[0], data[1], data[2]));
  const std::string payload = nefbm_fuzz::bytes(data + 3, size - 3);
  return nefbm_fuzz::guarded([&] {
    auto rows = nefbm::parse_alias_maps(payload, table);
    if (!rows) return;
    try {
      const nefbm::TableSampler s(table, std::move(*rows));
      for (const nefbm::Vec3 wr : {nefbm::Vec3{0, 0, 1}, nefbm::Vec3{0.6, 0, 0.8}, nefbm::Vec3{0.7, 0.7, 0.14}})
        for (const double u : {0.0, 0.3, 0.999999}) {
          const nefbm::TableSampler::Receiver r = s.receiver(wr);
          const nefbm::SampledDirection d = s.sample(r, {u, 1 - u, u, 0.5});
          if (d.valid && !(std::isfinite(d.pdf) && s.pdf(r, d.wi) >= 0.0)) {
            std::fprintf(stderr, "nefbm-fuzz: sampler gave pdf %g\n", d.pdf);
            std::abort();
          }
        }
    } catch (const nefbm::SamplerCheckError&) {
    }
  });
}
