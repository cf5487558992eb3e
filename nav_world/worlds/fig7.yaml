# The paper's Fig. 7: a long run (7 laps of the Fig. 9 room, 80 m, about 250 s at the
# speeds the controller reaches) with sharp localization disturbances at t = 100 s and t = 200 s:
# (a) 0.5 s of NAV200 data offset by 0.3 m, (b) the true pose jumping 0.3 m / 10 deg
# against odometry (wheel slip). No obstacles: this world is about localization.
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 1.20, y: 1.20, yaw: 0.0}
route: [{x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}]
obstacles: []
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
disturbances:
  - {t: 100.0, kind: measurement_offset, duration: 0.5, offset: 0.3}
  - {t: 200.0, kind: pose_jump, dx: 0.3, dy: 0.0, dyaw_deg: 10.0}
