# nav_tangent/ObstacleDetectorNodelet parameters. Every key is optional (defaults shown);
# an unknown key, a wrong type or a value out of range stops the nodelet at start-up with
# a message naming the key.

# Frame of the obstacles; readings are placed in it by tf at their own stamps.
map_frame: map
# Optional world file (nav_world format): the room's walls and the obstacles known in
# advance. Hits near either are not reported as new obstacles.
world_file: ""
# Which sensors to use (at least one): /scan (LMS291) and /sonar (ultrasonic ring).
use_laser: true
use_sonar: true
# Diagnostics warn when no reading could be placed for this long (s, 0.01 .. 60).
stale_after_s: 1.0
# /obstacles is published on every change and, unchanged, at least this often (s of
# reading time, 0.01 .. 10), stamped with the newest reading: the heartbeat by which the
# planner knows detection is looking (planner obstacles_max_age_s).
report_period_s: 0.1
# The laser's and the sonar's readings are taken in the order of their stamps: a reading
# waits until the other sensor has come up to its stamp, or until a reading this much
# newer has come (s of reading time, 0 .. 1; 0: arrival order). The two arrive interleaved
# as the transport had them, and the tracks depend on the order; in stamp order a replay
# computes what the live run computed. A reading that comes after its turn is taken at
# once and counted (diagnostics readings_out_of_order).
reorder_window_s: 0.02
# Hits within this distance of a wall or of a known obstacle belong to it (m, 0 .. 1).
wall_margin_m: 0.10
# Neighbouring laser hits further apart than this start a new cluster (m, 0.01 .. 1).
cluster_gap_m: 0.10
# Fewer hits than this in a cluster: ignored (3 .. 1000).
min_cluster_points: 3
# Laser hits further away are ignored: too few per obstacle to fit (m, 0.1 .. 80).
laser_max_range_m: 6.0
# Measurement sigmas of the circle fit (m).
laser_sigma_m: 0.01
sonar_sigma_m: 0.03
# Fitted radii stay in [min, max]; a cluster that wants the maximum is not round
# (furniture, a wall that is not in the world) and is dropped (m).
min_radius_m: 0.05
max_radius_m: 0.60
# The radius assumed before the data says otherwise, and how weakly (m).
prior_radius_m: 0.20
prior_radius_sigma_m: 0.15
# A cluster joins a track when its hits lie this close to the track's circle on
# average (m); a sonar echo when its range is within twice this of the track's surface.
association_gate_m: 0.10
# Free space this far beyond a track's near surface (laser beam or sonar cone) is a
# miss (m).
miss_tolerance_m: 0.15
# Sightings before a track is published as an obstacle (1 .. 1000).
confirm_hits: 3
# Misses in a row before a track is forgotten (1 .. 10000).
max_misses: 6
# An unconfirmed track not seen again for this long is dropped (s).
tentative_timeout_s: 1.0
# Range constraints kept per track, oldest dropped first (3 .. 100000).
max_constraints: 400
# A sighting's data is kept once the sensor moved this far since the last kept view (m).
min_view_spacing_m: 0.05
# A laser hit from a view not kept is averaged into the track's nearest laser
# constraint within this distance instead (at most 16 hits into one), so that every
# scan's noise averages out (m, 0 .. 1; 0: such hits are dropped).
merge_distance_m: 0.02
# A sonar-only track is confirmed once its echoes came from transducers this far
# apart (m).
min_sonar_baseline_m: 0.10
# A published obstacle is published again when it moved or grew by this much (m).
republish_change_m: 0.005
