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
};

struct ScenarioRecord {
  std::vector<Sample> truth;     ///< /ground_truth
  std::vector<Sample> estimate;  ///< /pose, at the same stamps as truth where possible
  std::vector<std::vector<Eigen::Vector2d>> plans;  ///< every /plan, in order
  std::vector<double> plan_times_s;
  double planned_length_m = 0.0;  ///< length of the first plan
  double wall_s = 0.0;            ///< wall time of the run
  double sim_s = 0.0;             ///< simulated time of the run
  bool reached = false;
  double reached_t_s = 0.0;
};

struct Metrics {
  bool reached = false;
  double time_to_goal_s = 0.0;    ///< from the first plan to the stop at the goal
  double path_length_m = 0.0;     ///< driven (true trajectory)
  double planned_length_m = 0.0;  ///< the first plan
  double final_position_error_m = 0.0;
  double min_clearance_m = 0.0;  ///< to the inflated obstacles (r_B + r_R); < 0: contact
  double loc_rms_m = 0.0, loc_max_m = 0.0, heading_rms_deg = 0.0;  ///< after the first 2 s
  std::vector<double> recovery_s;                                  ///< one per disturbance
  double real_time_factor = 0.0;
  int replans = 0;
  double time_ratio = 0.0;  ///< time_to_goal / (planned length / max wheel speed)
};

/// Localization errors are taken at the estimate's stamps against the truth interpolated
/// there, from 2 s on. recovery_s: for each disturbance, the time from its start until
/// the error is under 2 cm for good (0 when it never went over).
Metrics computeMetrics(const nav_world::World& world, const ScenarioRecord& record);

/// metrics.json text (keys as in SPEC.md, plus a few more).
std::string toJson(const Metrics& m);

/// Position error (m) of each estimate against the truth interpolated at its stamp.
std::vector<std::pair<double, double>> localizationErrors(const ScenarioRecord& record);

}  // namespace nav_sim
