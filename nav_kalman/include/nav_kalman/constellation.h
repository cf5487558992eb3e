// Global localization from unlabelled reflectors: the robot's pose from one constellation
// of observed reflectors and the map alone, without a prior (start-up without a pose,
// recovery after a kidnap). A landmark-mode NAV200/NAV350 without a landmark layout reports
// reflectors without ids; triangulation needs to know which map reflector each one is.
//
// Correspondences come from an invariant of the constellation: the distance between two
// observed reflectors, which a rigid motion keeps, against the map's inter-reflector
// distances (sorted once). Every observed pair whose distance matches a map pair within
// the noise gives two hypotheses (either assignment), each a sensor pose; a hypothesis is
// scored by how many observations it places on a map reflector (each reflector used once),
// refined by the weighted triangulation on those, and scored again. Hypotheses that land
// on a pose already found are not refined twice.
//
// Distinct poses that explain equally many observations are reported as ambiguous (a
// symmetric layout, or too few reflectors in view): the caller waits for more data instead
// of picking one.
#pragma once

#include <Eigen/Core>

#include <map>
#include <vector>

#include <nav_world/common.h>

#include "nav_kalman/ekf.h"

namespace nav_kalman {

/// One reflector as the device reports it: range (m) and bearing (rad, counter-clockwise)
/// in nav200_link.
struct RangeBearing {
  double range_m = 0.0;
  double bearing_rad = 0.0;
};

struct ConstellationOptions {
  double range_sigma_fraction = 0.03 / 1.7320508;  ///< as the localizer's
  double range_sigma_min_m = 0.002;
  double bearing_sigma_rad = 0.1 * 3.14159265358979 / 180.0;
  /// An observation is explained by a map reflector this many sigmas from where the
  /// candidate pose puts it (its position sigma: the larger of range and range * bearing).
  double gate_sigmas = 3.0;
  int min_explained = 3;       ///< a candidate explains at least this many observations
  double max_rms = 4.0;        ///< ... and its triangulation's normalized RMS is below this
  double distinct_m = 0.20;    ///< candidates further apart than this are different poses
  double distinct_rad = 0.10;  ///< ... or with headings further apart than this
  /// Throws nav_world::ConfigError naming the field.
  void validate() const;
};

struct PoseCandidate {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< base_link in map: x, y (m), yaw (rad)
  int explained = 0;                               ///< observations on a map reflector
  double rms_normalized = 0.0;                     ///< of the triangulation on those
  std::vector<int> ids;  ///< per observation: the map reflector's id (-1: unexplained)
};

struct GlobalMatch {
  /// Distinct poses, best first: most observations explained, then the lowest RMS.
  std::vector<PoseCandidate> candidates;
  /// Two or more distinct poses explain equally many observations.
  bool ambiguous = false;
  bool unique() const { return !candidates.empty() && !ambiguous; }
};

class ConstellationMatcher {
 public:
  /// The map: id -> position (m); mount: nav200_link in base_link. Throws ConfigError.
  ConstellationMatcher(const std::map<int, Eigen::Vector2d>& reflectors, const Mount& mount,
                       const ConstellationOptions& options);

  /// The poses that explain the observations (all from one place, in nav200_link).
  GlobalMatch match(const std::vector<RangeBearing>& observations) const;

  size_t reflectors() const { return points_.size(); }
  const ConstellationOptions& options() const { return options_; }

 private:
  struct MapPair {
    double distance_m;
    int a, b;  ///< indices into points_
  };
  struct Scored {
    int explained = 0;
    std::vector<int> index;  ///< per observation: index into points_ (-1: none)
  };
  /// Assigns each observation the nearest map reflector within its gate (each reflector
  /// to the closest observation only) for the sensor pose (x, y, psi).
  Scored score(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& sigma,
               const Eigen::Vector3d& sensor) const;
  Eigen::Vector3d sensorOf(const Eigen::Vector3d& base) const;

  std::vector<int> ids_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<MapPair> pairs_;  ///< every map pair, by distance
  Mount mount_;
  ConstellationOptions options_;
};

}  // namespace nav_kalman
