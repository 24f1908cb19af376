// Issue 3's figures: table build time (40 x 40 x 80 x 3 channels, a
// 3-reference material, 2 threads), ns per sampled direction against the same
// PMF sampled by binary search over a CDF (side by side, same run), ns per
// lookup, bytes per table and alias maps; and one clock cycle (BM_ClockCycle),
// to read the ns figures of the same run in cycles.

#include <algorithm>
#include <memory>
#include <type_traits>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "numeric/random.h"
#include "sampling/table_sampler.h"
#include "tables/brdf_table.h"

namespace nefbm {

namespace {

Material three_reference_paint() {
  std::vector<Reference> refs;
  const double lambdas[] = {0.45, 0.55, 0.65};
  const double ns[] = {1.52, 1.51, 1.50};
  for (int j = 0; j < 3; ++j) {
    ReferenceParams p;
    p.wavelength_um = lambdas[j];
    p.index = {ns[j], 0.0};
    p.first_surface = FirstSurface::cauchy(0.08, 0.12);
    p.rho_d = 0.04 + 0.02 * j;
    p.rho_v = 0.005;
    p.tau_deg = 20;
    p.omega_deg = 40;
    refs.emplace_back(p);
  }
  return Material(MaterialInfo{"b", "bench paint", "paint", "", {}}, std::move(refs), std::nullopt, 10.0);
}

constexpr Resolution kRes{40, 40, 80};

constexpr size_t kCells = static_cast<size_t>(kRes.n) * kRes.r;

// A sampler's PMFs as cumulative sums, for the binary-search comparison: all
// rows in one array, so a row's start is arithmetic (as the alias side's
// words come from the receiver without a load).
std::vector<double> cdf_rows(const TableSampler& sampler) {
  std::vector<double> cdf;
  for (const AliasMap& a : sampler.rows()) {
    double s = 0;
    for (size_t i = 0; i < a.size(); ++i) cdf.push_back(s += a.pmf(i));
  }
  return cdf;
}

struct Fixture {
  Material m = three_reference_paint();
  BrdfTable table = std::move(build_tables(m, {m.weights_for(default_channels()[1])}, kRes).front());
  TableSampler sampler{table};
  // The same PMFs as cumulative sums, for the binary-search comparison: all
  // rows in one array, so a row's start is arithmetic (as the alias side's
  // words come from the receiver without a load).
  std::vector<double> cdf = cdf_rows(sampler);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

std::vector<Vec3> receivers() {
  Rng rng(4);
  std::vector<Vec3> v(1024);
  for (Vec3& w : v) w = direction(Degrees(85.0 * rng.uniform()), Degrees(360.0 * rng.uniform()));
  return v;
}

void BM_BuildThreeChannels(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(state.range(0)));
  const Material m = three_reference_paint();
  std::vector<ReferenceWeights> w;
  for (const Channel& c : default_channels()) w.push_back(m.weights_for(c));
  for (auto _ : state) {
    std::vector<BrdfTable> tables = build_tables(m, w, kRes);
    std::vector<std::unique_ptr<TableSampler>> samplers;
    for (const BrdfTable& t : tables) samplers.push_back(std::make_unique<TableSampler>(t));
    benchmark::DoNotOptimize(samplers);
  }
}
BENCHMARK(BM_BuildThreeChannels)->Arg(2)->Arg(1)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildTablesOnly(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  const Material m = three_reference_paint();
  std::vector<ReferenceWeights> w;
  for (const Channel& c : default_channels()) w.push_back(m.weights_for(c));
  for (auto _ : state) benchmark::DoNotOptimize(build_tables(m, w, kRes));
}
BENCHMARK(BM_BuildTablesOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// A sampled direction with everything sample_direction() does (row
// interpolation, cell pick, position in the cell, direction, mixture pdf),
// the cell picked by the alias maps or, side by side, by binary search over
// the same PMF's CDF: the only difference between the two. "Valued" adds the
// table's BRDF at the direction, as sample() does (the renderer takes the
// value from eval instead, with all three channels).
// Each holds the CDF rows of the table it picks in (cdf_rows()), which only
// CdfPick reads.
struct AliasPick {  // the sampler's own: sample_direction() and sample()
  const double* cdf;
};
struct CdfPick {
  const double* cdf;
  uint32_t operator()(TableSampler::ChosenRow row, double u) const {
    const double* c = cdf + row.index * kCells;
    const size_t i = std::upper_bound(c, c + kCells, u * c[kCells - 1]) - c;
    return static_cast<uint32_t>(std::min(i, kCells - 1));
  }
};

// Every cell equally likely, the PMF not read: what a sampled direction costs
// without any pick by the PMF (the part the alias maps and the CDF share).
struct UniformPick {
  const double* cdf;
  uint32_t operator()(TableSampler::ChosenRow, double u) const {
    const uint32_t n = static_cast<uint32_t>(kCells);
    return std::min(static_cast<uint32_t>(u * n), n - 1);
  }
};

template <class Pick, bool kValued>
DirectionSample sample_given(const TableSampler& sampler, const TableSampler::Receiver& rc, const std::array<double, 4>& u,
                             const Pick& pick) {
  constexpr bool kAlias = std::is_same_v<Pick, AliasPick>;
  if constexpr (kValued && kAlias) return sampler.sample(rc, u);
  if constexpr (kValued && !kAlias) return sampler.sample_with(rc, u, pick);
  SampledDirection d;
  if constexpr (kAlias) d = sampler.sample_direction(rc, u);
  else d = sampler.sample_direction_with(rc, u, pick);
  return {d.wi, 0.0, d.pdf, d.valid};
}

template <class Pick, bool kValued>
DirectionSample sample_one(const TableSampler& sampler, const TableSampler::Receiver& rc, Rng& rng, const Pick& pick) {
  return sample_given<Pick, kValued>(sampler, rc, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()}, pick);
}

// wr at 1024 random directions: receiver preparation included, rows mostly
// out of cache (the worst case; a render's neighbouring pixels share rows).
template <class Pick, bool kValued>
void BM_Sample(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<Vec3> wr = receivers();
  const Pick pick{f.cdf.data()};
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sample_one<Pick, kValued>(f.sampler, f.sampler.receiver(wr[i++ & 1023]), rng, pick));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Sample<AliasPick, false>)->Name("BM_SampleAlias");
BENCHMARK(BM_Sample<CdfPick, false>)->Name("BM_SampleCdf");

// Receivers prepared once each (a path vertex prepares its receiver once for
// its sample, pdf and eval): the cost of one more sampled direction.
template <class Pick, bool kValued>
void BM_SamplePrepared(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<TableSampler::Receiver> rc;
  for (const Vec3& w : receivers()) rc.push_back(f.sampler.receiver(w));
  const Pick pick{f.cdf.data()};
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sample_one<Pick, kValued>(f.sampler, rc[i++ & 1023], rng, pick));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SamplePrepared<AliasPick, false>)->Name("BM_SamplePreparedAlias");
BENCHMARK(BM_SamplePrepared<CdfPick, false>)->Name("BM_SamplePreparedCdf");
BENCHMARK(BM_SamplePrepared<AliasPick, true>)->Name("BM_SamplePreparedAliasValued");
BENCHMARK(BM_SamplePrepared<CdfPick, true>)->Name("BM_SamplePreparedCdfValued");

// A catalog scene's worth of tables: 33 (11 materials x 3 channels) of the
// fixture's size, 3 MB of alias words and PMFs and 1 MB of CDF each, about
// twice this host's last-level cache (48 MiB) on the alias side and as much as
// it on the CDF side. Receivers prepared once, each at a random table: where a
// render's samples stand when its materials no longer fit in cache.
struct Catalog {
  static constexpr int kTables = 33;
  Material m = three_reference_paint();
  std::vector<std::unique_ptr<BrdfTable>> tables;
  std::vector<std::unique_ptr<TableSampler>> samplers;
  std::vector<std::vector<double>> cdfs;
  Catalog() {
    std::vector<ReferenceWeights> w;
    for (const Channel& c : default_channels()) w.push_back(m.weights_for(c));
    const std::vector<BrdfTable> channels = build_tables(m, w, kRes);
    for (int t = 0; t < kTables; ++t) {
      tables.push_back(std::make_unique<BrdfTable>(channels[t % channels.size()]));
      samplers.push_back(std::make_unique<TableSampler>(*tables.back()));
      cdfs.push_back(cdf_rows(*samplers.back()));
    }
  }
};

template <class Pick>
void BM_SampleCatalog(benchmark::State& state) {
  static const Catalog c;
  Rng pick_table(5);
  struct At {
    int table;
    TableSampler::Receiver rc;
  };
  std::vector<At> at;
  for (const Vec3& w : receivers()) {
    const int t = std::min(static_cast<int>(pick_table.uniform() * Catalog::kTables), Catalog::kTables - 1);
    at.push_back({t, c.samplers[t]->receiver(w)});
  }
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) {
    const At& a = at[i++ & 1023];
    benchmark::DoNotOptimize(sample_one<Pick, false>(*c.samplers[a.table], a.rc, rng, Pick{c.cdfs[a.table].data()}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleCatalog<AliasPick>)->Name("BM_SampleCatalogAlias");
BENCHMARK(BM_SampleCatalog<CdfPick>)->Name("BM_SampleCatalogCdf");
BENCHMARK(BM_SampleCatalog<UniformPick>)->Name("BM_SampleCatalogUniformCell");

// One receiver, prepared once: its two rows stay in cache, so this is the
// arithmetic alone.
template <class Pick, bool kValued>
void BM_SampleOneReceiver(benchmark::State& state) {
  const Fixture& f = fixture();
  const TableSampler::Receiver rc = f.sampler.receiver(direction(Degrees(37.0), Degrees(20.0)));
  const Pick pick{f.cdf.data()};
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(sample_one<Pick, kValued>(f.sampler, rc, rng, pick));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleOneReceiver<AliasPick, false>)->Name("BM_SampleOneReceiverAlias");
BENCHMARK(BM_SampleOneReceiver<CdfPick, false>)->Name("BM_SampleOneReceiverCdf");
BENCHMARK(BM_SampleOneReceiver<UniformPick, false>)->Name("BM_SampleOneReceiverUniformCell");
BENCHMARK(BM_SampleOneReceiver<AliasPick, true>)->Name("BM_SampleOneReceiverAliasValued");
BENCHMARK(BM_SampleOneReceiver<CdfPick, true>)->Name("BM_SampleOneReceiverCdfValued");

// The sampler alone: one receiver, in cache, on uniform numbers drawn before
// the timed loop (4096 sets, 128 KiB), as a renderer's own sampler hands
// them over; the figures above include drawing them.
template <class Pick>
void BM_SampleGivenUniforms(benchmark::State& state) {
  const Fixture& f = fixture();
  const TableSampler::Receiver rc = f.sampler.receiver(direction(Degrees(37.0), Degrees(20.0)));
  const Pick pick{f.cdf.data()};
  Rng rng(1);
  std::vector<std::array<double, 4>> u(4096);
  for (auto& x : u) x = {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sample_given<Pick, false>(f.sampler, rc, u[i++ & 4095], pick));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleGivenUniforms<AliasPick>)->Name("BM_SampleGivenUniformsAlias");
BENCHMARK(BM_SampleGivenUniforms<CdfPick>)->Name("BM_SampleGivenUniformsCdf");
BENCHMARK(BM_SampleGivenUniforms<UniformPick>)->Name("BM_SampleGivenUniformsUniformCell");

// Drawing the four uniform numbers a sampled direction takes (SplitMix64, as
// every sample benchmark above does): their share of those figures.
void BM_FourUniforms(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state) {
    const std::array<double, 4> u{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
    benchmark::DoNotOptimize(u);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FourUniforms);

// Preparing a receiver alone (its theta_r row coordinate and azimuth).
void BM_Receiver(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<Vec3> wr = receivers();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.sampler.receiver(wr[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Receiver);

// One cycle of this machine's clock: a chain of dependent integer adds, one a
// cycle on any x86-64 core. The host changes the clock between runs (by up to
// 1.7x here), so ns figures are read against this one from the same run.
void BM_ClockCycle(benchmark::State& state) {
  uint64_t x = 0;
  for (auto _ : state)
    for (int i = 0; i < 1000; ++i) {
#if defined(__x86_64__)
      asm volatile("add $1, %0" : "+r"(x));
#else
      benchmark::DoNotOptimize(x += 1);
#endif
    }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_ClockCycle);

// The PMF pick alone, alias against binary search over the CDF.
void BM_PickAlias(benchmark::State& state) {
  const Fixture& f = fixture();
  Rng rng(1);
  size_t row = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.sampler.rows()[row++ % 40].pick(rng.uniform()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PickAlias);

void BM_PickCdfBinarySearch(benchmark::State& state) {
  const Fixture& f = fixture();
  Rng rng(1);
  size_t row = 0;
  for (auto _ : state) {
    const double* c = f.cdf.data() + (row++ % 40) * kCells;
    benchmark::DoNotOptimize(std::upper_bound(c, c + kCells, rng.uniform() * c[kCells - 1]) - c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PickCdfBinarySearch);

void BM_Lookup(benchmark::State& state) {
  const Fixture& f = fixture();
  Rng rng(2);
  std::vector<TableCoords> c(1024);
  for (TableCoords& x : c) x = BrdfTable::coords(90 * rng.uniform(), 90 * rng.uniform(), 180 * rng.uniform(), kRes);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.table.lookup(c[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Lookup);

void BM_LookupFromDirections(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<Vec3> a = receivers();
  std::vector<Vec3> b = receivers();
  std::reverse(b.begin(), b.end());
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    benchmark::DoNotOptimize(f.table.lookup(BrdfTable::coords(a[k], b[k], kRes)));
  }
  state.counters["table_bytes"] = static_cast<double>(f.table.bytes());
  state.counters["alias_bytes"] = static_cast<double>(f.sampler.bytes());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LookupFromDirections);

}  // namespace

}  // namespace nefbm

BENCHMARK_MAIN();
