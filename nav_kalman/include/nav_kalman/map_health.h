// The reflector map's health while the localizer runs (ROS-free): per-reflector residual
// statistics from every scan, on the localizer's estimate.
//
// Each observation is placed in the map from the pose estimate (range along the ray,
// bearing across it, with their sigmas and the pose's) and given to the map reflector
// within near_radius_m of it, whether or not the filter accepted it (a moved reflector's
// observations fall outside the filter's gate). Per reflector, an exponentially forgetting
// (time constant window_s) information-weighted mean of those placements minus its map
// position is its estimated offset:
//  - moved: the offset is larger than moved_m and significant (its chi-square against zero,
//    with the placements' sigma and the pose's counted once, above moved_chi2) over at
//    least min_observations, and only a few reflectors are (most of them off at once is a
//    bias of the pose, not the map); the localizer then leaves the reflector out of the fix,
//    also while it is out of sight, until its offset falls below half of moved_m (never so
//    many that fewer than three are left);
//  - missing (covered or gone): within max_range_m of the sensor but not seen for
//    missing_after_s since it came into range;
// and observations near no map reflector, binned in cells of near_radius_m / 3 with the
// same forgetting, are an unmapped reflector once a cell (with its neighbours) has
// min_observations of them.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace nav_kalman {

struct MapHealthOptions {
  double near_radius_m = 0.3;  ///< an observation this close to a map reflector is of it
  double window_s = 4.0;       ///< forgetting time constant of the statistics
  double moved_m = 0.01;       ///< an offset above this (and significant): moved
  double moved_chi2 = 25.0;    ///< significance of the offset (2 dof; 25: 5 sigma)
  int min_observations = 20;   ///< (effective, after forgetting) before a verdict
  double missing_after_s = 3.0;
  double max_range_m = 28.0;  ///< the NAV200's: a reflector beyond is not expected
  void validate() const;      ///< throws ConfigError naming the field
};

/// One observation placed in the map: the sensor's position, the reflector's placement
/// and its covariance from the measurement alone (2 x 2, map; the pose's comes once per
/// reflector, in addScan).
struct PlacedObservation {
  Eigen::Vector2d sensor = Eigen::Vector2d::Zero();
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

struct ReflectorHealth {
  enum class State { kOk, kMoved, kMissing };
  int id = 0;
  State state = State::kOk;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< estimated, map frame (m)
  double offset_chi2 = 0.0;        ///< against zero, with the placements' and the pose's sigma
  double observations = 0.0;       ///< effective count in the window
  double last_seen_t = -1.0;       ///< -1: never
  double expected_since_t = -1.0;  ///< within range since (-1: out of range)
  double state_since_t = 0.0;
  bool moved = false;  ///< found moved, until its offset is back (kept while missing)
  double moved_since_t = 0.0;
};

struct UnmappedReflector {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double observations = 0.0;
};

class MapHealth {
 public:
  MapHealth(MapHealthOptions options, std::map<int, Eigen::Vector2d> map);

  /// One scan's observations at time t_s, placed from the estimate `robot` (base_link in
  /// map) with covariance `pose_cov` (x, y, yaw); `sensor`: the NAV200's position.
  void addScan(double t_s, const Eigen::Vector3d& robot, const Eigen::Matrix3d& pose_cov,
               const Eigen::Vector2d& sensor, const std::vector<PlacedObservation>& observations);
  /// The filter should leave this reflector out: moved (kept while out of sight), unless
  /// that would leave fewer than three.
  bool excluded(int id) const;
  const std::map<int, ReflectorHealth>& reflectors() const { return health_; }
  std::vector<UnmappedReflector> unmapped() const;
  /// One line per problem ("reflector 3 moved 0.050 m ..."), empty when all is well.
  std::vector<std::string> problems(double now_s) const;
  const MapHealthOptions& options() const { return options_; }

 private:
  struct Stats {
    Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
    Eigen::Vector2d eta = Eigen::Vector2d::Zero();
    double count = 0.0;
    double t = 0.0;  ///< of the last decay
  };
  struct Cell {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double count = 0.0;
    double t = 0.0;
  };
  void decay(Stats* s, double t) const;
  void decay(Cell* c, double t) const;

  MapHealthOptions options_;
  std::map<int, Eigen::Vector2d> map_;
  std::map<int, Stats> stats_;
  std::map<int, ReflectorHealth> health_;
  std::map<std::pair<long, long>, Cell> cells_;
  double now_ = 0.0;
  double first_t_ = -1.0;
};

}  // namespace nav_kalman
