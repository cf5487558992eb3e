// Table look-up vs direct fuzzylite inference, per evaluation (target: table <= 50 ns).
//   build/devel/lib/nav_fuzzy/nav_fuzzy_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "nav_fuzzy/lookup_table.h"

namespace {

std::vector<std::pair<double, double>> inputs() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> theta(-100.0, 100.0), dist(0.0, 1.2);
  std::vector<std::pair<double, double>> v(4096);
  for (auto& x : v) x = {theta(rng), dist(rng)};
  return v;
}

void BM_TableLookup(benchmark::State& state) {
  nav_fuzzy::FuzzyEngine engine(NAV_FUZZY_DEFAULT_FLL);
  const auto table = nav_fuzzy::LookupTable::compile(engine, 40);
  const auto in = inputs();
  size_t i = 0;
  for (auto _ : state) {
    const auto& x = in[i++ & 4095];
    benchmark::DoNotOptimize(table.lookup(x.first, x.second));
  }
}

void BM_DirectFuzzylite(benchmark::State& state) {
  nav_fuzzy::FuzzyEngine engine(NAV_FUZZY_DEFAULT_FLL);
  const auto in = inputs();
  size_t i = 0;
  for (auto _ : state) {
    const auto& x = in[i++ & 4095];
    benchmark::DoNotOptimize(engine.infer(x.first, x.second));
  }
}

void BM_CompileTable(benchmark::State& state) {
  nav_fuzzy::FuzzyEngine engine(NAV_FUZZY_DEFAULT_FLL);
  for (auto _ : state) {
    benchmark::DoNotOptimize(nav_fuzzy::LookupTable::compile(engine, 40).maxValue());
  }
}

BENCHMARK(BM_TableLookup);
BENCHMARK(BM_DirectFuzzylite)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompileTable)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
