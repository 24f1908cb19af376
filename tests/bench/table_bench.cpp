// Table build time (40 x 40 x 80 x 3 channels, a 3-reference material, 1 and
// 2 threads), ns per sampled direction and per pdf, ns per lookup, and bytes
// per table and alias maps. These explain a render's time; they justify
// nothing on their own (a sampler is measured by the whole render).

#include <algorithm>
#include <memory>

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

struct Fixture {
  Material m = three_reference_paint();
  BrdfTable table = std::move(build_tables(m, {m.weights_for(default_channels()[1])}, kRes).front());
  TableSampler sampler{table};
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

// A receiver prepared for each sample, as a path vertex does.
void BM_Sample(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<Vec3> wr = receivers();
  Rng rng(3);
  size_t i = 0;
  for (auto _ : state) {
    const TableSampler::Receiver rc = f.sampler.receiver(wr[i++ & 1023]);
    benchmark::DoNotOptimize(f.sampler.sample(rc, {rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Sample);

void BM_Pdf(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<Vec3> wr = receivers();
  std::vector<Vec3> wi = receivers();
  std::reverse(wi.begin(), wi.end());
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    benchmark::DoNotOptimize(f.sampler.pdf(f.sampler.receiver(wr[k]), wi[k]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pdf);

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
