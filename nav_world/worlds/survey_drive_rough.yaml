# survey_drive.yaml as a site has it before the survey (issue 22; nav_kalman/README.md,
# "Surveying the reflectors"): reflectors 1 and 5 measured (the anchors: they fix the map
# frame), the other six placed by eye from a drawing, each 0.3 m off the true position.
# The starting map of survey_reflectors; the simulator drives in survey_drive.yaml.
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 1.20, y: 1.20, yaw: 0.0}
route: [{x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}]
obstacles: []
reflectors:
  - {id: 1, x: 0.0, y: 1.0}  # an anchor: measured
  - {id: 2, x: -0.290, y: 3.078}
  - {id: 3, x: -0.191, y: 4.768}
  - {id: 4, x: 2.203, y: 5.456}
  - {id: 5, x: 5.0, y: 4.5}  # an anchor: measured
  - {id: 6, x: 4.700, y: 2.503}
  - {id: 7, x: 4.880, y: 0.225}
  - {id: 8, x: 1.782, y: -0.206}
sensors:
  nav200: {x: 0.0, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  # Realistic odometry (nav_world/README.md): slip, the left wheel 0.5 % larger, whole ticks.
  encoders: {slip_sigma: 0.05, left_wheel_radius_error: 0.005}
