// The paper's robot (the shipped worlds' robot section) as the cores' options: the options
// structs hold no robot geometry of their own (it is the world file's).
#pragma once

#include "nav_drivers/encoder_odometry.h"
#include "nav_drivers/wheel_controller.h"

namespace nav_drivers::testing {

inline OdometryOptions paperOdometry() {
  OdometryOptions o;
  o.wheel_radius_m = 0.075;
  o.wheel_base_m = 0.40;
  o.encoder_ticks_per_rev = 2048;
  return o;
}

inline WheelControlOptions paperControl() {
  WheelControlOptions o;
  o.max_speed_mps = 0.5;
  o.max_accel_mps2 = 1.0;
  return o;
}

}  // namespace nav_drivers::testing
