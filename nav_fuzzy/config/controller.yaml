# nav_fuzzy/ControllerNodelet parameters (defaults shown). An unknown key, a wrong type or
# a value out of range stops the nodelet at start-up with a message naming the key.

# FLL file with the paper's controller (variables, terms and rules are checked). The
# launch file sets it to $(find nav_fuzzy)/fll/paper_controller.fll.
# fll_file: ...
# Grid cells of the look-up table between consecutive membership breakpoints (1 .. 1000);
# 40 keeps the table within 1 % of direct inference.
table_cells_per_piece: 40
# The robot's geometry and limits come from the world file (world_file: its robot
# section's max_wheel_speed, the speed the table's fastest cell ZE/F maps to;
# max_wheel_accel; wheel_base, for /cmd_vel), and from nowhere else.
# world_file: ...
# track: a speed profile along the plan from the wheels' limits (full speed on lines, the
# wheel-limited speed on arcs, braking ahead of arcs, corners and the goal), the plan's
# curvature fed forward, the fuzzy table in the loop for the corrections, a stop and a
# turn on the spot at corners. paper: the paper's controller alone (Fig. 5).
mode: track
# track: a heading change of the plan above this at one of its points (2 cm apart) is a
# corner: stop and turn on the spot (rad, 0.01 .. 3).
corner_rad: 0.2
# track: the profile's share of the wheels' speed and acceleration, the rest left for the
# corrections (0.1 .. 1).
profile_margin: 1.0
# Distance along the plan to the point theta_E is measured to (m, 0.01 .. 2; track: on
# the plan's tangent at the robot's projection).
lookahead_m: 0.15
# The goal counts as reached within this distance (m, 0.001 .. 1).
goal_tolerance_m: 0.02
# Brake to arrive this close to the goal (m, <= goal_tolerance_m).
stop_distance_m: 0.002
# pose: one control step per /pose message (the odometry rate, 100 Hz in the simulator;
# the loop then runs as fast as the poses come); timer: at control_rate_hz.
trigger: pose
# Timer rate, in ROS time (sim time in the simulator): the control rate with trigger
# timer, the staleness check with trigger pose (Hz, 1 .. 1000).
control_rate_hz: 50.0
# Stop when the newest /pose is older than this (s, 0.01 .. 10).
pose_timeout_s: 0.5
# Steer on /pose_predicted (the paper's k+1 estimate) while it is this fresh (s, 0 .. 10).
predicted_pose_timeout_s: 0.2
# Stop when the plan is older than this (s; 0 = plans do not expire).
plan_timeout_s: 0.0
map_frame: map
base_frame: base_link
