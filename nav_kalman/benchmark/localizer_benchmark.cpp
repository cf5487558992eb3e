// Predict + update for one NAV200 scan of 8 reflectors (target <= 5 us):
//   build/devel/lib/nav_kalman/nav_kalman_benchmark
#include <benchmark/benchmark.h>

#include "nav_kalman/ekf.h"
#include "small_sim.h"

namespace {

void BM_PredictAndUpdateOneScan(benchmark::State& state) {
  nav_kalman::testing::SmallSim sim;
  const auto scan = sim.scan(nullptr);  // 8 reflectors
  nav_kalman::Ekf ekf;
  nav_kalman::Vector5 x;
  x << sim.pose.x(), sim.pose.y(), sim.pose.z(), 0.45, 0.15;
  const nav_kalman::NoiseModel noise;
  for (auto _ : state) {
    ekf.reset(x, nav_kalman::Matrix5::Identity() * 1e-4);
    // One prediction per observation (each is applied at its own instant), then the update.
    for (size_t i = 0; i < scan.range_m.size(); ++i) {
      ekf.predict({0.0007, 0.0007, 0.0016, 0.45, 0.15}, 0.40, noise);
      benchmark::DoNotOptimize(ekf.correctReflector(sim.reflectors.at(scan.id[i]), scan.range_m[i],
                                                    scan.bearing_rad[i], 0.04, 0.001, sim.mount,
                                                    1e9));
    }
  }
  state.counters["reflectors"] = static_cast<double>(scan.range_m.size());
}

BENCHMARK(BM_PredictAndUpdateOneScan);

}  // namespace

BENCHMARK_MAIN();
