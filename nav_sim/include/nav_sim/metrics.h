// Scenario metrics (../shared/SPEC.md, run_scenario's metrics.json) from recorded
// trajectories. ROS-free.
#pragma once

#include <nav_world/world.h>
#include <Eigen/Core>

#include <string>
#include <vector>

namespace nav_sim {

struct Sample {
  double t_s;
  double x, y, yaw;
  /// /pose only: the position's largest standard deviation from its covariance (0: none).
  double sigma_xy_m = 0.0;
};

/// One /obstacles message: the detected circles (raw, not inflated) at its stamp.
struct DetectionSnapshot {
  double t_s;
  std::vector<Eigen::Vector3d> circles;  ///< x, y, radius
};

/// One /scan message; beam i at angle_min + i * increment in laser_link.
struct ScanSample {
  double t_s;
  double angle_min_rad, increment_rad;
  std::vector<float> ranges;
};

/// One /sonar message (transducer `index` of the ring).
struct SonarSample {
  double t_s;
  int index;
  double range_m;
};

/// One /wheel_cmd message: the controller's command, m/s at each rim, at its stamp.
struct WheelCommand {
  double t_s;
  double left_mps, right_mps;
};

struct ScenarioRecord {
  std::vector<Sample> truth;     ///< /ground_truth
  std::vector<Sample> estimate;  ///< /pose, at the same stamps as truth where possible
  std::vector<std::vector<Eigen::Vector2d>> plans;  ///< every /plan, in order
  std::vector<double> plan_times_s;
  double planned_length_m = 0.0;  ///< length of the first plan
  int plans_missed = 0;           ///< /plan messages the monitor did not get (gaps in header.seq)
  double wall_s = 0.0;            ///< wall time of the run
  double sim_s = 0.0;             ///< simulated time of the run
  bool reached = false;
  double reached_t_s = 0.0;
  std::string end_reason;  ///< nav_sim::Verdict::reason: "reached", "time limit: ...", ...
  // Obstacle detection (runs with the detector; empty with the oracle)
  std::vector<DetectionSnapshot> detections;  ///< every /obstacles message, in order
  std::vector<ScanSample> scans;              ///< every /scan message, in order
  std::vector<SonarSample> sonar;             ///< every /sonar message, in order
  std::vector<WheelCommand> wheel_commands;   ///< every /wheel_cmd message, in order
  double laser_mount_x_m = 0.0;               ///< laser_link ahead of base_link (world)
  /// Mounts of the sonar ring on base_link (x, y, yaw), by index; cone full angle.
  std::vector<Eigen::Vector3d> sonar_mounts;
  double sonar_fov_rad = 0.0;  ///< the world's sensors.sonar
  double sight_range_m = 6.0;  ///< sightings count up to this range
};

/// How detection did on one obstacle of the world that was not known in advance.
struct ObstacleMetrics {
  int index = 0;  ///< in world.obstacles
  /// Three or more laser beams ended on it (within sight_range_m), or a sonar echo came
  /// from it (its surface at the echo's range inside the cone).
  bool sighted = false;
  bool detected = false;  ///< published on /obstacles
  double first_sight_s = 0.0, detected_s = 0.0;
  /// The first /plan within 0.5 s of the detection (NaN: the path did not need to change).
  double replan_s = 0.0;
  double center_error_m = 0.0, radius_error_m = 0.0;  ///< the last estimate published
};

struct Metrics {
  bool reached = false;
  std::string end_reason;         ///< why the run ended (ScenarioRecord::end_reason)
  double time_to_goal_s = 0.0;    ///< from the first plan to the stop at the goal
  double path_length_m = 0.0;     ///< driven (true trajectory)
  double planned_length_m = 0.0;  ///< the first plan
  double final_position_error_m = 0.0;
  double min_clearance_m = 0.0;  ///< to the inflated obstacles (r_B + r_R); < 0: contact
  double loc_rms_m = 0.0, loc_max_m = 0.0, heading_rms_deg = 0.0;  ///< after the first 2 s
  std::vector<double> recovery_s;                                  ///< one per disturbance
  /// A wrong pose that claims to be right: /pose over kOverconfidentErrorM off while its
  /// covariance's 3 sigma is under that (issue 19's failure), over the whole run. The
  /// number of such poses and the longest stretch of them (s; a kidnap shows only once a
  /// whole scan has seen it, 0.125 s at 8 Hz).
  int overconfident_poses = 0;
  double overconfident_max_s = 0.0;
  double real_time_factor = 0.0;
  int replans = 0;
  int plans_missed = 0;     ///< /plan messages not received: replans and time_ratio are wrong
  double time_ratio = 0.0;  ///< time_to_goal / (planned length / max wheel speed)
  // Tracking: the true position against the plan being executed at that instant.
  double cross_track_max_m = 0.0, cross_track_rms_m = 0.0;
  double cross_track_max_t_s = 0.0;  ///< where the worst one was
  /// The worst outside the first 2 s of motion (from the first plan with points) and the
  /// 2 s after each disturbance: the windows in which the robot starts from rest and the
  /// estimate it steers by settles (as for loc_rms_m, loc_max_m).
  double cross_track_max_undisturbed_m = 0.0;
  Eigen::Vector2d cross_track_max_at = Eigen::Vector2d::Zero();
  /// The minimum time of the executed plan under the world's wheel limits
  /// (nav_tangent::minimumTime: stop and turn where the heading jumps), and
  /// time_to_goal / time_limit. NaN when not reached.
  double time_limit_s = 0.0, time_ratio_to_limit = 0.0;
  /// The wheel commands against the world's limits (max_wheel_speed, max_wheel_accel):
  /// the largest |speed| of either wheel, and the largest |change| of either wheel's
  /// command over the time between two consecutive command stamps.
  int wheel_commands = 0;
  double wheel_speed_max_mps = 0.0, wheel_accel_max_mps2 = 0.0;
  double wheel_accel_max_t_s = 0.0;  ///< the stamp of the command that changed fastest
  // Obstacle detection
  std::vector<ObstacleMetrics> obstacles;
  int obstacles_sighted = 0, obstacles_detected = 0;
  /// False tracks over the whole run: published circles that match no obstacle of the
  /// world, and second circles on one obstacle in the same message (duplicates), counted
  /// once per place (circles within 0.1 m of an earlier false one are the same track),
  /// however briefly they were published.
  int false_detections = 0;
  int false_detections_at_end = 0;  ///< of those, in the last message
  double center_error_mean_m = 0.0, center_error_max_m = 0.0;
  double radius_error_mean_m = 0.0, radius_error_max_m = 0.0;  ///< absolute
  double sight_to_detect_max_s = 0.0;
  double sight_to_replan_mean_s = 0.0, sight_to_replan_max_s = 0.0;  ///< where a replan followed
  /// Drops below half the maximum speed on the way (not within 1 m of a waypoint or the
  /// goal); late: the drop began within 2 s after a replan.
  int slowdowns = 0, late_detection_slowdowns = 0;
};

/// Localization errors are taken at the estimate's stamps against the truth interpolated
/// there, from 2 s on. recovery_s: for each disturbance, the time from its start until
/// the error is under 2 cm for good (0 when it never went over).
Metrics computeMetrics(const nav_world::World& world, const ScenarioRecord& record);

/// metrics.json text (keys as in SPEC.md, plus a few more).
std::string toJson(const Metrics& m);
/// text as a JSON string literal, quotes included.
std::string jsonQuoted(const std::string& text);

/// The tracking figures of `m` (cross_track_*, time_limit_s, time_ratio_to_limit) from
/// the true trajectory and the plans: each truth sample from the first plan to the stop
/// against the plan in force at its stamp (the last one published before it), measured
/// to that plan's polyline near the robot's progress along it. The executed plan is each
/// plan up to where the robot was when the next one came, then the next; where they join
/// is neither a corner nor a bend (the robot could not know the new plan before).
void trackingMetrics(const nav_world::World& world, const ScenarioRecord& record, Metrics* m);

/// The wheel_* figures of `m` from record.wheel_commands.
void wheelCommandMetrics(const ScenarioRecord& record, Metrics* m);

/// Position error (m) of each estimate against the truth interpolated at its stamp.
std::vector<std::pair<double, double>> localizationErrors(const ScenarioRecord& record);

/// The error and the 3-sigma bound of Metrics::overconfident_poses (m).
constexpr double kOverconfidentErrorM = 0.10;

}  // namespace nav_sim
