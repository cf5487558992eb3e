// The localizer: the EKF driven in time order by wheel odometry and NAV200 data, with
// data association, gating, initialisation and recovery by triangulation.
//
// Time: every input carries its own stamp (s). Wheel samples advance the filter; a
// measurement older than the filter (a NAV200 scan arrives after its revolution ended,
// each reflector seen at its own instant within it) rewinds to the state snapshot before
// it and replays the logged wheel samples and measurements from there, so that every
// observation is applied at the instant it was taken. Measurements newer than the last
// wheel sample wait for odometry to reach them. Older than the history: rejected (stale).
#pragma once

#include <Eigen/Core>

#include <deque>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nav_world/common.h>

#include "nav_kalman/constellation.h"
#include "nav_kalman/ekf.h"
#include "nav_kalman/map_health.h"
#include "nav_kalman/triangulation.h"

namespace nav_kalman {

using nav_world::ConfigError;  ///< thrown by validate(), naming the field

struct LocalizerOptions {
  double wheel_radius_m = 0.0;  ///< > 0: the world's robot section (nav_kalman::fromWorld)
  double wheel_base_m = 0.0;    ///< > 0: the world's robot section
  Mount mount;                  ///< nav200_link in base_link
  std::map<int, Eigen::Vector2d> reflectors;       ///< id -> map position (m)
  double range_sigma_fraction = 0.03 / 1.7320508;  ///< sigma of range / range (+-3 % uniform)
  double range_sigma_min_m = 0.002;
  double bearing_sigma_rad = 0.1 / 1.7320508 * 3.14159265358979 / 180.0;  ///< +-0.1 deg uniform
  NoiseModel noise;
  double gate_chi2 = 13.8;              ///< per observation (2 dof, 99.9 %)
  double association_gate_chi2 = 9.21;  ///< for unlabelled reflectors (2 dof, 99 %)
  double pose_gate_chi2 = 16.3;         ///< NAV200 pose (3 dof, 99.9 %)
  /// Consecutive failing scans before triangulating; in positioning mode, consecutive
  /// NAV200 poses outside the gate before the filter is reset to the last of them.
  int recovery_scans = 3;
  /// ... when the triangulated heading agrees with the estimate within
  /// recovery_heading_rad (a position-only disagreement: likely a glitch of the data).
  int recovery_scans_translation = 5;
  double recovery_heading_rad = 0.05;  ///< about 3 deg
  double triangulation_max_rms = 4.0;  ///< accept a triangulation whose normalized RMS is below
  /// Unlabelled reflectors (start-up, recovery): the constellation's gate, in sigmas.
  double global_gate_sigmas = 3.0;
  double history_s = 2.0;          ///< how far back a late measurement may reach
  double reset_sigma_xy_m = 0.05;  ///< covariance after a (re)initialisation
  double reset_sigma_theta_rad = 0.035;
  /// Added to the reported covariance while the newest scan disagrees with the estimate
  /// (a kidnap, slip: until the recovery), so that a wrong pose never claims to be right.
  double lost_sigma_xy_m = 0.5;
  double lost_sigma_theta_rad = 0.35;
  /// Unlabelled reflectors, after the filter lost track: when several poses explain the
  /// scan equally well (a near-symmetric layout) and exactly one of them is within this
  /// distance and heading of the estimate, that one is taken (slip or a pushed robot move
  /// it less than that; a kidnap is what may be elsewhere). It stays unconfirmed(), its
  /// covariance widened by the lost sigmas, until a scan's reflectors single it out
  /// (a unique match: kept if it agrees, followed if not). 0: never (wait, as at start-up).
  double recovery_prior_m = 1.0;
  double recovery_prior_rad = 0.5;
  /// The map's health (map_health.h): per-reflector residual statistics, and a reflector
  /// found moved left out of the fix (exclude_moved) until it is back.
  MapHealthOptions health;
  bool exclude_moved = true;
  /// Throws ConfigError naming the field.
  void validate() const;
};

/// Wheel joint positions (cumulative, rad) and velocities (rad/s) at one instant.
struct WheelSample {
  double t_s = 0.0;
  double left_rad = 0.0, right_rad = 0.0;
  double left_radps = 0.0, right_radps = 0.0;
};

/// One revolution of the head; reflector i was seen at stamp + scan_time * bearing / (2 pi).
struct ReflectorScan {
  double stamp_s = 0.0;
  double scan_time_s = 0.0;
  std::vector<double> range_m, bearing_rad;
  std::vector<int> id;  ///< -1: unknown, associated against the map
};

/// The NAV200's own pose (positioning mode): nav200_link in map, with covariance.
struct SensorPose {
  double t_s = 0.0;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

struct LocalizerStats {
  long wheel_samples = 0;
  long scans = 0;
  long observations = 0;   ///< reflector observations applied at least once
  long accepted = 0;       ///< ... and accepted when last applied
  long rejected_gate = 0;  ///< innovation outside the chi-square gate
  long unknown_id = 0;     ///< labelled with an id not in the map
  long unassociated = 0;   ///< unlabelled, no map reflector within the gate
  long ambiguous = 0;      ///< unlabelled, several map reflectors within the gate
  long poses_accepted = 0, poses_rejected = 0;
  long stale = 0;            ///< older than the history
  long out_of_order = 0;     ///< wheel samples going back in time
  long invalid = 0;          ///< NaN/Inf or malformed input
  long recoveries = 0;       ///< re-initialisations by triangulation
  long pose_recoveries = 0;  ///< re-initialisations on the NAV200's pose (positioning mode)
  long global_matches = 0;   ///< constellation matches of unlabelled reflectors tried
  long ambiguous_poses = 0;  ///< ... that found several poses explaining the data equally
  long prior_resolved = 0;   ///< ... of them decided by the estimate (recovery_prior_m)
  long confirmed = 0;        ///< unconfirmed poses that a unique match then confirmed
  long excluded_moved = 0;   ///< observations of a reflector found moved, left out
  /// The candidate poses of the last ambiguous match (base_link in map), until a pose is
  /// found.
  std::vector<Eigen::Vector3d> ambiguous_candidates;
  double last_innovation_range_m = 0.0, last_innovation_bearing_rad = 0.0;
  std::string last_problem;  ///< tagged text of the last rejected input
};

class Localizer {
 public:
  explicit Localizer(LocalizerOptions options);

  /// Sets the pose (base_link in map: x, y, yaw) at time t_s, e.g. rviz "2D Pose Estimate".
  void setPose(double t_s, const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance);

  /// Advances the filter to the sample's time. Returns false for a rejected sample.
  bool addWheels(const WheelSample& sample);
  /// Logs the scan's observations at their own instants (and replays if they are late).
  void addScan(const ReflectorScan& scan);
  void addSensorPose(const SensorPose& pose);

  bool initialized() const { return initialized_; }
  double time() const { return time_; }  ///< time of the current estimate
  const Ekf& ekf() const { return ekf_; }
  StateVector predictAhead(double dt_s) const { return ekf_.predictAhead(dt_s); }
  /// The filter's covariance, widened by the lost sigmas while lost() or unconfirmed()
  /// (what to publish).
  StateMatrix reportedCovariance() const;
  /// The newest scan's observations mostly disagree with the estimate.
  bool lost() const { return lost_; }
  /// The pose was taken among equally good ones because it was nearest the estimate
  /// (recovery_prior_m), and no scan has singled it out since.
  bool unconfirmed() const { return unconfirmed_; }
  const LocalizerStats& stats() const { return stats_; }
  /// The reflector map's health, from every scan since the start (map_health.h).
  const MapHealth& mapHealth() const { return health_; }
  const LocalizerOptions& options() const { return options_; }
  /// The map reflector an unlabelled observation (range m, bearing rad in nav200_link)
  /// would be matched to from the current estimate: the nearest by Mahalanobis distance
  /// within association_gate_chi2; kAmbiguousMatch when two or more are within the gate,
  /// nothing when none is.
  static constexpr int kAmbiguousMatch = -2;
  std::optional<int> associate(double range_m, double bearing_rad) const;

 private:
  struct Event {
    enum class Kind { kReflector, kSensorPose, kReset };
    double t = 0.0;
    Kind kind = Kind::kReflector;
    long scan = -1;
    double range = 0.0, bearing = 0.0;
    int id = -1;
    bool seen = false;  ///< applied at least once (for the statistics)
    /// Counted in its scan's outcome as accepted (+1) or failed (-1) when last applied;
    /// taken back when it is replayed.
    int counted = 0;
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  };
  struct Snapshot {
    double t;
    StateVector x;
    StateMatrix P;
    bool initialized;
  };
  struct ScanOutcome {
    int accepted = 0, failed = 0;
    double first_t = 0.0, last_t = 0.0;
  };

  void insertEvent(const Event& e);
  /// The reset to base_link at the NAV200 pose `e` (positioning mode).
  Event resetOnSensorPose(const Event& e) const;
  void replayFrom(double t);
  void process(double until_t);
  void predictTo(double t);
  void applyEvent(Event& e);
  void applyReflector(Event& e);
  void checkRecovery();
  /// The scans processed since the last call, placed on the estimate, into health_.
  void checkMapHealth();
  struct MovedObservation {
    RangeBearing at_r;          ///< from the sensor at t_r
    Eigen::Vector2d in_base_r;  ///< the reflector in base_link at t_r
    int id = -1;
  };
  /// The observations of `scan`, each moved by odometry from its own instant to t_r.
  std::vector<MovedObservation> movedObservations(long scan, double t_r) const;
  /// The observations of `scan` matched to map reflectors (labelled ones), at t_r.
  std::vector<MatchedObservation> labelledAt(long scan, double t_r) const;
  /// The unlabelled constellation at t_r: `scan`'s observations and, while a match is
  /// ambiguous, those of the scans since (up to 1 s back), one per reflector.
  std::vector<RangeBearing> constellationAt(long scan, double t_r) const;
  bool hasUnlabelled(long scan) const;
  bool wheelsAt(double t, double* left, double* right, double* vl, double* vr) const;
  void trim();
  void problem(long* counter, const std::string& text);

  LocalizerOptions options_;
  ConstellationMatcher matcher_;
  MapHealth health_;
  long last_health_scan_ = -1;
  Ekf ekf_;
  bool initialized_ = false;
  double time_ = 0.0;
  std::deque<WheelSample> wheels_;
  std::deque<Snapshot> snapshots_;  ///< state after each wheel sample
  std::vector<Event> events_;       ///< sorted by time
  size_t next_event_ = 0;           ///< first event not yet processed
  std::map<long, ScanOutcome> scans_;
  long scan_count_ = 0;
  long last_checked_scan_ = -1;
  bool lost_ = false;
  double reinitialised_t_ = -1e18;  ///< instant of the last re-initialisation by recovery
  long ambiguous_since_scan_ = -1;  ///< first scan of an unresolved ambiguity (-1: none)
  bool unconfirmed_ = false;        ///< see unconfirmed()
  double user_pose_t_ = -1e18;      ///< stamp of the last setPose
  /// Positioning mode: NAV200 poses outside the gate in a row (as first applied), and how
  /// many of them disagreed in position only.
  int rejected_poses_ = 0, rejected_poses_translation_ = 0;
  LocalizerStats stats_;
};

}  // namespace nav_kalman
