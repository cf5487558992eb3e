// Obstacle detection benchmarks (Google Benchmark; built, not run, by CI):
//   BM_DetectorScan/N   one 181-beam LMS291 scan into a detector that tracks N obstacles
//                       (the room grows with N), the robot driving across the room
//   BM_DetectorSonar/N  one ultrasonic reading, same worlds
//   BM_FitCircle/K      the circle fit alone on K laser constraints
// At 75 scans/s plus 120 sonar readings/s, the detector's share of one core is
// 75 x scan + 120 x sonar.
//   build/devel/lib/nav_tangent/nav_tangent_detector_benchmark
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "../test/synthetic_sensors.h"
#include "nav_tangent/obstacle_detector.h"

namespace {

using nav_tangent::Circle;
using nav_tangent::DetectorOptions;
using nav_tangent::ObstacleDetector;
using nav_tangent::SensorPose;
using nav_tangent::synthetic::SensorWorld;

/// N obstacles (r 0.1 .. 0.3 m, 0.5 m apart or more) in a square room growing with N,
/// clear of the robot's lane along y = 1.0. Seeded.
SensorWorld makeWorld(int n) {
  SensorWorld w;
  w.x_max = w.y_max = std::max(5.0, 1.5 * std::sqrt(static_cast<double>(n)) + 3.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.5, w.x_max - 0.5), rad(0.1, 0.3);
  for (int attempts = 0; static_cast<int>(w.obstacles.size()) < n && attempts < 100000;
       ++attempts) {
    const Circle c{{pos(rng), pos(rng)}, rad(rng)};
    if (std::abs(c.center.y() - 1.0) < c.radius + 0.5) continue;
    bool clear = true;
    for (const auto& o : w.obstacles)
      clear = clear && (o.center - c.center).norm() > o.radius + c.radius + 0.5;
    if (clear) w.obstacles.push_back(c);
  }
  return w;
}

DetectorOptions options(const SensorWorld& w) {
  DetectorOptions o;
  o.has_room = true;
  o.room_x_max_m = w.x_max;
  o.room_y_max_m = w.y_max;
  o.laser_max_range_m = 8.0;
  return o;
}

/// Scans along the lane, the robot facing into the room (+y, turned 30 deg to +x).
std::vector<nav_tangent::LaserScanInput> drive(const SensorWorld& w, int count) {
  std::vector<nav_tangent::LaserScanInput> scans;
  scans.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double x = 0.5 + (w.x_max - 1.0) * k / count;
    scans.push_back(w.scan(SensorPose{x, 1.0, 1.0}, 0.0133 * k, 0.01, static_cast<unsigned>(k)));
  }
  return scans;
}

void BM_DetectorScan(benchmark::State& state) {
  const SensorWorld w = makeWorld(static_cast<int>(state.range(0)));
  const auto scans = drive(w, 600);
  ObstacleDetector detector(options(w));
  for (int k = 0; k < 300; ++k) detector.addScan(scans[static_cast<size_t>(k)]);  // warm: tracks
  size_t k = 300;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.addScan(scans[k]));
    k = k + 1 < scans.size() ? k + 1 : 300;
  }
  state.counters["tracks"] = static_cast<double>(detector.tracks().size());
  state.counters["obstacles"] = static_cast<double>(w.obstacles.size());
}
BENCHMARK(BM_DetectorScan)->Arg(2)->Arg(24)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_DetectorSonar(benchmark::State& state) {
  const SensorWorld w = makeWorld(static_cast<int>(state.range(0)));
  ObstacleDetector detector(options(w));
  for (const auto& s : drive(w, 300)) detector.addScan(s);
  std::vector<nav_tangent::SonarInput> readings;
  for (int k = 0; k < 240; ++k) {
    const int ring = k / 12;  // 12 readings a ring, 20 rings along the lane
    const double x = 0.5 + (w.x_max - 1.0) * ring / 20.0;
    const double a = -M_PI / 2 + M_PI * (k % 12 + 0.5) / 12 + 1.0;
    readings.push_back(
        w.sonar(SensorPose{x + 0.2 * std::cos(a), 1.0 + 0.2 * std::sin(a), a}, 4.0 + 0.01 * k));
  }
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.addSonar(readings[k]));
    k = (k + 1) % readings.size();
  }
  state.counters["tracks"] = static_cast<double>(detector.tracks().size());
}
BENCHMARK(BM_DetectorSonar)->Arg(2)->Arg(24)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_FitCircle(benchmark::State& state) {
  const Circle truth{{2.0, 3.0}, 0.25};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<nav_tangent::RangeConstraint> data;
  const auto n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i) {
    const double a = -2.5 + 1.5 * i / n;
    data.push_back(
        {truth.center + (truth.radius + noise(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a)),
         0.0, 0.01});
  }
  const DetectorOptions o;
  for (auto _ : state)
    benchmark::DoNotOptimize(nav_tangent::fitCircle(data, Circle{{1.9, 2.9}, 0.12}, o));
}
BENCHMARK(BM_FitCircle)->Arg(10)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
