# A test room for global localization (issue 19): six reflectors on the walls of a
# 6 m x 4 m rectangle, placed so that the layout is the same after a half turn about the
# room's centre (x, y) -> (6 - x, 4 - y). A NAV200 reporting unlabelled reflectors sees
# exactly the same from a pose and from its half-turned twin, wherever the robot drives:
# the localizer must report the pose ambiguous and never lock on to one of them.
room: {x_min: 0.0, y_min: 0.0, x_max: 6.0, y_max: 4.0}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 1.5, y: 1.2, yaw: 0.3}
goal: {x: 4.5, y: 2.8}
obstacles: []
reflectors:
  - {id: 1, x: 0.0, y: 1.0}
  - {id: 2, x: 0.0, y: 3.0}
  - {id: 3, x: 2.0, y: 0.0}
  - {id: 4, x: 6.0, y: 3.0}
  - {id: 5, x: 6.0, y: 1.0}
  - {id: 6, x: 4.0, y: 4.0}
sensors:
  nav200: {x: 0.0, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  # Realistic odometry (nav_world/README.md): slip, the left wheel 0.5 % larger, whole ticks.
  encoders: {slip_sigma: 0.05, left_wheel_radius_error: 0.005}
