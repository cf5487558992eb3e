# The soak lap (scripts/soak.sh): the Fig. 7 loop round the Fig. 9 room with two obstacles
# on its right leg, found by detection on the first lap and kept after it. The obstacles
# stand left of the leg, so the path passes them on their +x side and a Fig. 7 pose jump
# (+0.3 m in x) moves the robot away from them, never into a collision circle.
# The soak sets off one Fig. 7 disturbance a lap, half way along the first leg (nav_sim's
# soak_monitor, through the simulator's ~disturb).
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 1.20, y: 1.20, yaw: 0.0}
route: [{x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}]
obstacles:
  - {x: 3.40, y: 2.20, radius: 0.20, known: false}
  - {x: 3.40, y: 3.40, radius: 0.20, known: false}
reflectors:
  - {id: 1, x: 0.0, y: 1.0}
  - {id: 2, x: 0.0, y: 3.0}
  - {id: 3, x: 0.0, y: 5.0}
  - {id: 4, x: 2.5, y: 5.5}
  - {id: 5, x: 5.0, y: 4.5}
  - {id: 6, x: 5.0, y: 2.5}
  - {id: 7, x: 5.0, y: 0.5}
  - {id: 8, x: 2.0, y: 0.0}
sensors:
  nav200: {x: 0.0, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  # Realistic odometry (nav_world/README.md): slip, the left wheel 0.5 % larger, whole ticks.
  encoders: {slip_sigma: 0.05, left_wheel_radius_error: 0.005}
