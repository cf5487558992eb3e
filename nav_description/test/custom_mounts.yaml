# A robot whose mounts are all off the world format's defaults: the tf that
# robot_state_publisher makes of the generated URDF must follow every one of them.
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.0}
robot: {radius: 0.25, wheel_base: 0.36, wheel_radius: 0.06,
        encoder_ticks_per_rev: 1024, max_wheel_speed: 0.4, max_wheel_accel: 0.8}
sensors:
  nav200: {x: 0.05, y: -0.02, yaw: 0.1, z: 1.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  sonar: {count: 8, mount_radius: 0.25, z: 0.2}
  lms291: {x: 0.12, z: 0.35}
