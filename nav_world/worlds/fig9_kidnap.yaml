# The Fig. 9 room with a kidnap (issue 19): 3 s into the route the robot is lifted and set
# down 1.3 m to the west, turned a quarter turn, against odometry (the ground truth jumps,
# the encoders see nothing). The localizer must find itself again from the unlabelled
# reflectors alone, never claiming a wrong pose, and the robot still reaches the goal from
# where it was set down; obstacles unknown until sensed, as in Fig. 9.
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 2.55, y: 0.95, yaw: 1.64}
goal: {x: 2.30, y: 4.40}
obstacles:
  - {x: 2.10, y: 3.45, radius: 0.20, known: false}
  - {x: 2.80, y: 2.25, radius: 0.20, known: false}
# Eight reflectors on the walls, at most 2.5 m apart, none hidden from the whole room.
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
  # The paper's robot found these obstacles with its ultrasonic ring on the way, the
  # near one first: the scanner is limited to 2 m here so that detection finds them in
  # the paper's order (with 8 m it sees both from the start).
  lms291: {max_range: 2.0}
disturbances:
  - {t: 3.0, kind: pose_jump, dx: -1.3, dy: 0.0, dyaw_deg: 90.0}
