// The reflector survey (ROS-free): every reflector's map position from a recorded drive,
// by a batch least-squares over the whole trajectory and the reflector positions at once.
//
// Unknowns: the robot's pose at each NAV200 revolution (x, y, heading in map), every
// reflector's position except the anchors', and the two wheels' scale errors. Factors:
//  - wheel odometry between consecutive revolutions (the localizer's motion model and
//    noise, nav_kalman::motionModel, with the scales applied);
//  - each reflector observation (range, bearing in nav200_link) at its own instant within
//    the revolution (the head's timing: stamp + scan_time * bearing / 2 pi), the robot
//    moved there from the revolution's pose by odometry; a Huber loss, and a chi-square
//    gate on the converged solution against outliers;
//  - weak priors: the starting map's positions (prior_sigma_m) and the start pose, which
//    only matter where the data say nothing (a reflector seen from one place only).
// The anchors (two or three reflectors whose positions the user measured) stay fixed:
// ranges and bearings only see the reflectors relative to the robot, so the map frame's
// origin and heading must come from reflectors the user knows.
//
// Association: by position. The drive is taken in windows of window_s; each new window
// starts from dead reckoning off the solved one, its observations go to the nearest
// reflector within association_radius_m in the map, and after each solve every
// observation is associated again on the solved trajectory. Observations near no
// reflector are clustered: a dense cluster seen over some time is a reflector missing from
// the starting map (a new id). The NAV200's own labels are not used (they come from the
// device's copy of the old map).
//
// Solver: Levenberg-Marquardt on the sparse normal equations (Eigen's SimplicialLDLT).
// Reflector covariances from the inverse of the final normal matrix, scaled up by the
// reduced chi-square when the residuals are larger than the noise model says.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "nav_kalman/ekf.h"
#include "nav_kalman/localizer.h"

namespace nav_kalman {

struct SurveyOptions {
  double wheel_radius_m = 0.0;  ///< > 0 (the world's robot section)
  double wheel_base_m = 0.0;    ///< > 0
  Mount mount;                  ///< nav200_link in base_link
  double range_sigma_fraction = 0.03 / 1.7320508;
  double range_sigma_min_m = 0.002;
  double bearing_sigma_rad = 0.1 / 1.7320508 * 3.14159265358979 / 180.0;
  NoiseModel noise;                 ///< odometry noise (the localizer's)
  double wheel_scale_sigma = 0.01;  ///< prior on each wheel's scale error (1 %)
  double prior_sigma_m = 0.3;       ///< the starting map's reflectors: how rough
  double start_sigma_m = 0.3;       ///< the start pose's prior
  double start_sigma_rad = 0.1;
  double association_radius_m = 0.4;   ///< < half the smallest spacing between reflectors
  double window_s = 10.0;              ///< the drive is solved growing by this much
  double huber_sigmas = 3.0;           ///< observations beyond: linear loss
  double gate_chi2 = 13.8;             ///< observations beyond (2 dof, 99.9 %): outliers
  int new_min_observations = 30;       ///< a new reflector: at least this many observations
  double new_min_span_s = 2.0;         ///< ... over at least this long
  double new_cluster_radius_m = 0.25;  ///< ... within this of their centre (range noise)
  int max_iterations = 30;             ///< per solve
  void validate() const;               ///< throws ConfigError naming the field
};

struct SurveyInput {
  std::vector<WheelSample> wheels;  ///< time-ordered
  std::vector<ReflectorScan> scans;
  std::map<int, Eigen::Vector2d> start_map;              ///< may be rough, partial; anchors exact
  std::set<int> anchors;                                 ///< ids in start_map, at least two
  double start_t_s = 0.0;                                ///< the start pose's instant
  Eigen::Vector3d start_pose = Eigen::Vector3d::Zero();  ///< base_link in map there
};

struct SurveyedReflector {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< zero for anchors, unseen ones
  int observations = 0;                                  ///< used in the final solution
  int outliers = 0;                                      ///< associated but outside the gate
  bool anchor = false;
  bool found = false;    ///< not in the starting map: found from unassociated observations
  bool seen = true;      ///< false: no observation (kept from the starting map)
  double moved_m = 0.0;  ///< from its starting-map position
  double rms_range_m = 0.0, rms_bearing_rad = 0.0;
};

struct SurveyTrajectoryPoint {
  double t_s = 0.0;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< base_link in map
};

struct SurveyResidual {
  double t_s = 0.0;
  int id = -1;                              ///< -1: not associated
  double range_m = 0.0, bearing_rad = 0.0;  ///< measured minus predicted
  bool outlier = false;
};

struct SurveyResult {
  std::vector<SurveyedReflector> reflectors;  ///< by id
  std::vector<SurveyTrajectoryPoint> trajectory;
  std::vector<SurveyResidual> residuals;
  double wheel_scale_left = 0.0, wheel_scale_right = 0.0;
  int observations = 0, used = 0, outliers = 0, unassociated = 0;
  int iterations = 0;              ///< Levenberg-Marquardt steps over all solves
  double reduced_chi2 = 0.0;       ///< of the used observations (1: as the noise model says)
  std::vector<std::string> notes;  ///< what the user should know (unseen, found reflectors)
};

/// Progress: the drive's seconds solved so far, of the whole.
using SurveyProgress = std::function<void(double done_s, double total_s)>;

/// Throws std::invalid_argument for an input it cannot survey (fewer than two anchors,
/// an anchor missing from the start map, no scans within the odometry's time span).
SurveyResult survey(const SurveyInput& input, const SurveyOptions& options,
                    const SurveyProgress& progress = {});

/// The options from the localizer's (geometry, noise; the rest default).
SurveyOptions surveyOptionsFrom(const LocalizerOptions& localizer);

}  // namespace nav_kalman
