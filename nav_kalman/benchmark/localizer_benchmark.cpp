// Predict + update for one NAV200 scan of 8 reflectors (target <= 5 us), and one global
// match of unlabelled reflectors against a map of 8 and of 40 (6 in view; targets <= 1 ms
// and <= 20 ms, issue 19):
//   build/devel/lib/nav_kalman/nav_kalman_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "nav_kalman/constellation.h"
#include "nav_kalman/ekf.h"
#include "small_sim.h"

namespace {

void BM_PredictAndUpdateOneScan(benchmark::State& state) {
  nav_kalman::testing::SmallSim sim;
  const auto scan = sim.scan(nullptr);  // 8 reflectors
  nav_kalman::Ekf ekf;
  nav_kalman::StateVector x;
  x << sim.pose.x(), sim.pose.y(), sim.pose.z(), 0.45, 0.15, 0.0, 0.0;
  const nav_kalman::NoiseModel noise;
  for (auto _ : state) {
    ekf.reset(x, nav_kalman::StateMatrix::Identity() * 1e-4);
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

/// The map: the Fig. 9 room's 8 reflectors, or 40 at random in a 30 x 20 m hall.
std::map<int, Eigen::Vector2d> benchMap(int count) {
  if (count == 8) return nav_kalman::testing::SmallSim{}.reflectors;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.0, 30.0), y(0.0, 20.0);
  std::map<int, Eigen::Vector2d> map;
  for (int id = 1; id <= count; ++id) map[id] = Eigen::Vector2d(x(rng), y(rng));
  return map;
}

void BM_GlobalMatchSixObserved(benchmark::State& state) {
  const auto map = benchMap(static_cast<int>(state.range(0)));
  const nav_kalman::Mount mount{0.05, 0.0, 0.0};
  const nav_kalman::ConstellationMatcher matcher(map, mount, nav_kalman::ConstellationOptions{});
  // The six reflectors nearest to a pose inside the map, seen with +-3 % range noise.
  const Eigen::Vector2d at =
      state.range(0) == 8 ? Eigen::Vector2d(2.5, 2.0) : Eigen::Vector2d(15, 10);
  std::vector<std::pair<double, Eigen::Vector2d>> by_range;
  by_range.reserve(map.size());
  for (const auto& [id, p] : map) by_range.emplace_back((p - at).norm(), p);
  std::sort(by_range.begin(), by_range.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<nav_kalman::RangeBearing> obs;
  for (size_t k = 0; k < 6; ++k) {
    const Eigen::Vector2d d = by_range[k].second - (at + Eigen::Vector2d(0.05, 0.0));
    obs.push_back({d.norm() * (k % 2 ? 1.02 : 0.98), std::atan2(d.y(), d.x())});
  }
  for (auto _ : state) benchmark::DoNotOptimize(matcher.match(obs));
  state.counters["map"] = static_cast<double>(map.size());
}

BENCHMARK(BM_GlobalMatchSixObserved)->Arg(8)->Arg(40)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
