#include "nav_kalman/world_options.h"

#include <algorithm>
#include <cmath>

namespace nav_kalman {

LocalizerOptions fromWorld(const nav_world::World& world, LocalizerOptions base) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double sqrt3 = std::sqrt(3.0);
  base.wheel_radius_m = world.robot.wheel_radius_m;
  base.wheel_base_m = world.robot.wheel_base_m;
  base.reflectors.clear();
  for (const auto& r : world.reflectors) base.reflectors[r.id] = r.position_m;
  if (world.nav200) {
    const auto& n = *world.nav200;
    base.mount = Mount{n.x_m, n.y_m, n.yaw_rad};
    // A noiseless simulated sensor still gets a small sigma (the filter needs R > 0).
    base.range_sigma_fraction = std::max(n.range_noise_pct / 100.0 / sqrt3, 1e-4);
    base.bearing_sigma_rad = std::max(n.bearing_noise_deg / sqrt3, 0.005) * kDeg;
    base.health.max_range_m = n.max_range_m;
  }
  base.validate();
  return base;
}

}  // namespace nav_kalman
