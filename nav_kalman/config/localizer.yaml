# nav_kalman/LocalizerNodelet parameters. world_file is required (the launch file sets
# it): the reflector map, robot geometry (wheel radius and base) and the NAV200 mounting
# and noise come from it. Every other key is optional (defaults shown); an unknown key,
# a wrong type or a value out of range stops the nodelet at start-up, naming the key.

# Chi-square gate per reflector observation (2 dof; 13.8 = 99.9 %).
gate_chi2: 13.8
# Gate for associating an unlabelled reflector (id -1) with the map (2 dof; 9.21 = 99 %).
association_gate_chi2: 9.21
# Gate for the NAV200's own pose (3 dof; 16.3 = 99.9 %).
pose_gate_chi2: 16.3
# Consecutive scans with most observations rejected before re-initialising by
# triangulation (1 .. 100); at 8 Hz, 3 scans = 0.375 s.
recovery_scans: 3
# ... unless the triangulated heading agrees with the estimate within recovery_heading_rad
# (rad): a position-only disagreement is more likely a glitch of the NAV200 data than slip,
# so it waits for recovery_scans_translation failing scans (5 = 0.625 s), bridging shorter
# glitches with odometry (>= recovery_scans).
recovery_scans_translation: 5
recovery_heading_rad: 0.05
# Accept a triangulation whose residual RMS, in sigmas, is below this.
triangulation_max_rms: 4.0
# Unlabelled reflectors, start-up and recovery (the constellation matched against the
# map, no prior): a map reflector explains an observation within this many sigmas of its
# position (0.5 .. 10).
global_gate_sigmas: 3.0
# How far back a late measurement may reach (s, 0.2 .. 30).
history_s: 2.0
# Covariance after a (re)initialisation: sigma of x and y (m) and of the heading (rad).
reset_sigma_xy_m: 0.05
reset_sigma_theta_rad: 0.035
# Added to the published covariance (/pose, /pose_predicted) while the newest scan's
# reflectors mostly disagree with the estimate (kidnap, slip), until the recovery: a
# wrong pose never claims to be right. Sigma of x and y (m) and of the heading (rad).
lost_sigma_xy_m: 0.5
lost_sigma_theta_rad: 0.35
# Unlabelled reflectors, lost after a jump: when several poses explain a scan equally well
# (a near-symmetric layout) and only one is within recovery_prior_m (m) and
# recovery_prior_rad (rad) of the estimate, that one is taken, its published covariance
# widened by the lost sigmas until a scan's reflectors single it out. 0: wait instead.
recovery_prior_m: 1.0
recovery_prior_rad: 0.5
# Smallest range sigma (m); otherwise sigma = range * range_noise_pct / 100 / sqrt(3).
range_sigma_min_m: 0.002
# The reflector map's health (/diagnostics "reflector map"; nav_kalman/README.md): a
# reflector whose observations sit consistently more than reflector_moved_m (m) off its
# map position (over a window of about reflector_window_s, s) is reported moved and, with
# exclude_moved_reflectors, left out of the fix until it is back; one in range but not seen
# for reflector_missing_after_s (s) is reported missing (covered or gone); observations of
# an unmapped reflector are reported where they cluster.
exclude_moved_reflectors: true
reflector_moved_m: 0.01
reflector_window_s: 4.0
reflector_missing_after_s: 3.0
# Odometry noise: wheel distance variance per metre (m^2/m), position and heading random
# walk for unmodelled slip (m^2/s, rad^2/s); the published covariance is consistent with
# them on realistic odometry (nav_kalman/README.md, NEES). The wheels' scale errors (the
# filter learns them): variance at the first start (1 % sigma) and random walk (1/s).
wheel_m2_per_m: 1.0e-6
slip_xy_m2_per_s: 1.0e-8
slip_theta_rad2_per_s: 1.0e-6
wheel_scale_initial_var: 1.0e-4
wheel_scale_var_per_s: 1.0e-10
map_frame: map
odom_frame: odom
left_joint: left_wheel_joint
right_joint: right_wheel_joint
# /pose_predicted is the state this far ahead (the paper's k+1; one control step, s).
prediction_horizon_s: 0.02
# /nav200/pose: always (a NAV200 in positioning mode) | fallback (only while no reflector
# scan came for fallback_after_s; which one comes first then depends on arrival order, so
# a bag replay may start differently from the live run) | never (reflector scans only:
# they carry the same information, better, each at its own instant).
nav200_pose_mode: never
fallback_after_s: 1.0
# Broadcast map->odom (REP 105).
publish_tf: true
