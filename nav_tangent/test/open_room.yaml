# The planner rostest's world: a room far larger than the goals it sends, no known
# obstacles, and the paper's robot (r_R = 0.30 m).
room: {x_min: -10.0, y_min: -10.0, x_max: 10.0, y_max: 10.0}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
obstacles: []
