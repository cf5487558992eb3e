# A larger room (12 m x 8 m) with 24 round obstacles, all unknown until sensed.
# Layout drawn once with seed 20261213 and kept fixed; start and goal in opposite corners.
room: {x_min: 0.0, y_min: 0.0, x_max: 12.0, y_max: 8.0}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 0.80, y: 0.80, yaw: 0.59}
goal: {x: 11.20, y: 7.20}
obstacles:
  - {x: 3.84, y: 2.72, radius: 0.24, known: false}
  - {x: 5.70, y: 5.68, radius: 0.32, known: false}
  - {x: 6.93, y: 1.72, radius: 0.20, known: false}
  - {x: 3.09, y: 5.70, radius: 0.15, known: false}
  - {x: 7.94, y: 6.25, radius: 0.17, known: false}
  - {x: 10.12, y: 1.22, radius: 0.30, known: false}
  - {x: 8.98, y: 3.50, radius: 0.20, known: false}
  - {x: 3.29, y: 1.09, radius: 0.16, known: false}
  - {x: 8.63, y: 6.61, radius: 0.18, known: false}
  - {x: 6.92, y: 1.03, radius: 0.14, known: false}
  - {x: 9.43, y: 1.40, radius: 0.14, known: false}
  - {x: 9.84, y: 6.43, radius: 0.22, known: false}
  - {x: 8.89, y: 2.18, radius: 0.24, known: false}
  - {x: 3.39, y: 5.21, radius: 0.24, known: false}
  - {x: 7.22, y: 6.25, radius: 0.26, known: false}
  - {x: 3.64, y: 3.85, radius: 0.34, known: false}
  - {x: 5.94, y: 3.12, radius: 0.33, known: false}
  - {x: 2.07, y: 4.22, radius: 0.22, known: false}
  - {x: 2.85, y: 6.84, radius: 0.17, known: false}
  - {x: 1.92, y: 2.73, radius: 0.15, known: false}
  - {x: 1.71, y: 5.21, radius: 0.28, known: false}
  - {x: 5.30, y: 6.47, radius: 0.14, known: false}
  - {x: 1.02, y: 4.69, radius: 0.21, known: false}
  - {x: 7.77, y: 2.41, radius: 0.14, known: false}
# Not symmetric under a half turn about the centre (reflectors 2 and 5 are off their
# mirror places): a NAV200 reporting unlabelled reflectors sees the same from two places
# in a symmetric layout, and the localizer would report the pose ambiguous (issue 19).
reflectors:
  - {id: 1, x: 0.0, y: 1.5}
  - {id: 2, x: 0.0, y: 3.2}
  - {id: 3, x: 0.0, y: 6.5}
  - {id: 4, x: 3.0, y: 8.0}
  - {id: 5, x: 7.5, y: 8.0}
  - {id: 6, x: 9.0, y: 8.0}
  - {id: 7, x: 12.0, y: 6.5}
  - {id: 8, x: 12.0, y: 4.0}
  - {id: 9, x: 12.0, y: 1.5}
  - {id: 10, x: 9.0, y: 0.0}
  - {id: 11, x: 6.0, y: 0.0}
  - {id: 12, x: 3.0, y: 0.0}
sensors:
  nav200: {x: 0.0, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  # Realistic odometry (nav_world/README.md): slip, the left wheel 0.5 % larger, whole ticks.
  encoders: {slip_sigma: 0.05, left_wheel_radius_error: 0.005}
