// Planner benchmarks (Google Benchmark; built, not run, by CI):
//   BM_Exact/N, BM_Paper/N  planning time among N random obstacles (targets: exact
//                           <= 50 us at N = 10, <= 5 ms at N = 200, one core)
//   BM_Grid/N               an 8-connected grid A* at 5 cm on the same worlds (baseline)
// Counters report the path lengths, so paper vs exact vs grid can be read off one run:
//   build/devel/lib/nav_tangent/nav_tangent_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>
#include <vector>

#include "nav_tangent/planner.h"

namespace {

using Eigen::Vector2d;
using nav_tangent::Circle;

constexpr double kRobotRadius = 0.30;

struct World {
  std::vector<Circle> obstacles;  // raw
  Vector2d start, goal;
  double side_m = 0;
};

/// N raw obstacles (r 0.05 .. 0.20 m, at least 0.05 m apart) in a square whose area grows
/// with N (about 2.25 m^2 per obstacle), start and goal in opposite corners. Seeded.
World makeWorld(int n, unsigned seed) {
  World w;
  w.side_m = std::max(4.0, 1.5 * std::sqrt(static_cast<double>(n)) + 2.0);
  w.start = {0.5, 0.5};
  w.goal = {w.side_m - 0.5, w.side_m - 0.5};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(1.0, w.side_m - 1.0);
  std::uniform_real_distribution<double> rad(0.05, 0.20);
  int attempts = 0;
  while (static_cast<int>(w.obstacles.size()) < n && ++attempts < 100000) {
    const Circle c{{pos(rng), pos(rng)}, rad(rng)};
    bool ok = (c.center - w.start).norm() > c.radius + kRobotRadius + 0.1 &&
              (c.center - w.goal).norm() > c.radius + kRobotRadius + 0.1;
    for (const auto& o : w.obstacles)
      ok &= (o.center - c.center).norm() > o.radius + c.radius + 0.05;
    if (ok) w.obstacles.push_back(c);
  }
  return w;
}

/// 8-connected A* on a 5 cm occupancy grid (cells whose centre is inside a collision
/// circle are blocked); returns the path length in metres, or -1 when there is none.
double gridAStar(const World& w, double cell_m) {
  const auto circles = nav_tangent::inflate(w.obstacles, kRobotRadius);
  const int n = static_cast<int>(std::ceil(w.side_m / cell_m));
  std::vector<uint8_t> blocked(static_cast<size_t>(n) * n, 0);
  for (const auto& c : circles) {
    const int x0 = std::max(0, static_cast<int>((c.center.x() - c.radius) / cell_m));
    const int x1 = std::min(n - 1, static_cast<int>((c.center.x() + c.radius) / cell_m));
    const int y0 = std::max(0, static_cast<int>((c.center.y() - c.radius) / cell_m));
    const int y1 = std::min(n - 1, static_cast<int>((c.center.y() + c.radius) / cell_m));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vector2d p((x + 0.5) * cell_m, (y + 0.5) * cell_m);
        if ((p - c.center).norm() < c.radius) blocked[static_cast<size_t>(y) * n + x] = 1;
      }
    }
  }
  auto cell_of = [&](const Vector2d& p) {
    return static_cast<int>(p.y() / cell_m) * n + static_cast<int>(p.x() / cell_m);
  };
  const int start = cell_of(w.start), goal = cell_of(w.goal);
  const int gx = goal % n, gy = goal / n;
  auto h = [&](int c) {
    const int dx = std::abs(c % n - gx), dy = std::abs(c / n - gy);
    return cell_m * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  std::vector<double> g(static_cast<size_t>(n) * n, INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[start] = 0.0;
  open.push({h(start), start});
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == goal) return g[c];
    if (f > g[c] + h(c) + 1e-12) continue;
    const int cx = c % n, cy = c / n;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= n || y >= n || blocked[static_cast<size_t>(y) * n + x]) continue;
        const int nb = y * n + x;
        const double cost = g[c] + cell_m * (dx && dy ? std::sqrt(2.0) : 1.0);
        if (cost < g[nb]) {
          g[nb] = cost;
          open.push({cost + h(nb), nb});
        }
      }
    }
  }
  return -1.0;
}

void runPlanner(benchmark::State& state, nav_tangent::Method method) {
  const World w = makeWorld(static_cast<int>(state.range(0)), 7);
  nav_tangent::PlannerOptions options;
  options.method = method;
  options.robot_radius_m = kRobotRadius;
  const nav_tangent::Planner planner(options);
  nav_tangent::PlanResult result;
  for (auto _ : state) {
    result = planner.plan(w.start, {w.goal}, w.obstacles);
    benchmark::DoNotOptimize(result.path.segments.data());
  }
  state.counters["obstacles"] = static_cast<double>(w.obstacles.size());
  state.counters["length_m"] = result.ok() ? result.path.length() : -1.0;
  state.counters["straight_m"] = (w.goal - w.start).norm();
}

void BM_Exact(benchmark::State& state) { runPlanner(state, nav_tangent::Method::kExact); }
void BM_Paper(benchmark::State& state) { runPlanner(state, nav_tangent::Method::kPaper); }

void BM_Grid(benchmark::State& state) {
  const World w = makeWorld(static_cast<int>(state.range(0)), 7);
  double length = 0.0;
  for (auto _ : state) {
    length = gridAStar(w, 0.05);
    benchmark::DoNotOptimize(length);
  }
  state.counters["obstacles"] = static_cast<double>(w.obstacles.size());
  state.counters["length_m"] = length;
}

BENCHMARK(BM_Exact)->Arg(1)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Paper)->Arg(1)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Grid)->Arg(1)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
