// Localizer options from a world file (nav_world): reflector map, robot geometry, the
// NAV200's mounting and noise.
#pragma once

#include <nav_world/world.h>

#include "nav_kalman/localizer.h"

namespace nav_kalman {

/// Reads robot.wheel_radius, robot.wheel_base, reflectors and sensors.nav200 (mount x,
/// y, yaw; range_noise_pct and bearing_noise_deg, both read as uniform +- bounds, so
/// sigma = bound / sqrt(3)) into `base`, leaving its other fields as they are.
LocalizerOptions fromWorld(const nav_world::World& world, LocalizerOptions base = {});

}  // namespace nav_kalman
