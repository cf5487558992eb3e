# nav_tangent/PlannerNodelet parameters. Every key but world_file is optional (defaults
# shown); an unknown key, a wrong type or a value out of range stops the nodelet at
# start-up with a message naming the key.

# exact: globally shortest path (tangent graph + A*); paper: the paper's greedy method.
method: exact
# r_R, the robot's safety radius by which obstacles are inflated, is the world file's
# robot.radius (and nowhere else).
# Extra inflation on top of r_R, room for tracking error (m, 0 .. 1).
clearance_margin_m: 0.03
# A robot at most this deep inside a collision circle (tracking error) is planned from
# the nearest boundary point; deeper is an error (m, 0 .. 0.5).
start_inside_tolerance_m: 0.05
# Paper method: give up after this many corners (1 .. 10000).
paper_max_corners: 64
# Frame of poses, obstacles and the plan.
map_frame: map
# Spacing of the poses of /plan (m, 0.001 .. 0.02).
path_spacing_m: 0.02
# How long to wait for tf when a goal arrives in another frame (s, 0 .. 10).
transform_timeout_s: 0.2
# World file (nav_world format), required: the robot's radius, and the room, the known
# obstacles and the route when it has them. The launch file sets it.
# world_file: ...
# Plan the world file's route (or goal) as soon as the first pose arrives.
route_from_world: false
# > 0: obstacle detection must be looking. While its newest /obstacles (the detector
# reports every report_period_s) is older than this against the pose, or none has come,
# the plan is withheld (an empty /plan: the robot stops, TANGENT_DETECTION_BLIND), and
# replanned from where the robot is once detection reports again. 0: /obstacles is not
# watched (obstacles from an oracle, or known only). navigation.launch sets 1.0 when it
# runs the detector (s, 0 .. 60).
obstacles_max_age_s: 0.0
# A plan made while the robot moves starts with a straight lead-in along its heading, as
# long as it needs to brake to a stop at the world's max_wheel_accel (heading-continuous
# replans: the robot never meets a plan that turns away under it). false: every plan
# starts where the robot is.
heading_continuous: true
