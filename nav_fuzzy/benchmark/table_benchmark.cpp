// Table look-up vs direct fuzzylite inference, per evaluation (target: table <= 50 ns);
// one controller step in each mode on a Fig. 9-sized plan (target: <= 2 us).
//   build/devel/lib/nav_fuzzy/nav_fuzzy_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "nav_fuzzy/controller.h"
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

/// One step of the controller on a 3.5 m plan of points 2 cm apart (a line, a quarter
/// arc, a line), the robot a few millimetres off it and moving along it.
void BM_ControllerStep(benchmark::State& state) {
  nav_fuzzy::FuzzyEngine engine(NAV_FUZZY_DEFAULT_FLL);
  nav_fuzzy::ControllerOptions o;
  o.mode =
      state.range(0) == 0 ? nav_fuzzy::ControllerMode::kTrack : nav_fuzzy::ControllerMode::kPaper;
  o.max_wheel_speed_mps = 0.5;
  o.max_wheel_accel_mps2 = 1.0;
  o.wheel_base_m = 0.4;
  nav_fuzzy::Controller controller(nav_fuzzy::LookupTable::compile(engine, 40), o);
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 100; ++i) path.emplace_back(0.02 * i, 0.0);
  for (int i = 1; i <= 40; ++i) {
    const double a = -M_PI / 2 + M_PI / 2 * i / 40.0;
    path.emplace_back(2.0 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
  }
  for (int i = 1; i <= 50; ++i) path.emplace_back(2.5, 0.5 + 0.02 * i);
  controller.setPath(path);
  double x = 0.1;
  for (auto _ : state) {
    // 0.5 mm a step along the first line; back to its start (a new plan, about one step
    // in 3000) at its end.
    x += 0.0005;
    if (x > 1.8) {
      x = 0.1;
      controller.setPath(path);
    }
    benchmark::DoNotOptimize(controller.step({x, 0.003, 0.01}, 0.01));
  }
}

BENCHMARK(BM_TableLookup);
BENCHMARK(BM_ControllerStep)->Arg(0)->Arg(1)->ArgNames({"paper"});
BENCHMARK(BM_DirectFuzzylite)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompileTable)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
