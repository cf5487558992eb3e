// Obstacle detection for the Tangent planner (paper section III.A: the obstacles are not
// known in advance; the ultrasonic ring and the laser scanner find them on the way).
// ROS-free: sensor readings come in with the sensor's pose in the map frame, round
// obstacles come out in the map frame.
//
// Every measurement becomes a range constraint |c - s| = r + rho on a circle (centre c,
// radius rho): a laser hit at point p gives s = p, r = 0; a sonar echo (cone model: the
// nearest surface anywhere inside the cone) gives s = the transducer, r = the range.
// A track collects the constraints of the sightings associated with it and is refitted
// by damped Gauss-Newton on all of them (plus a weak prior on rho), so that views from
// several places along the route pin the circle down better than any single scan.
//
// Per laser scan: hits outside the room or within wall_margin_m of a wall are dropped,
// the rest split into clusters where neighbouring hits are further apart than
// cluster_gap_m, each cluster with min_cluster_points or more is fitted and either joins
// the track whose circle it lies on or starts a new one. A track is confirmed after
// confirm_hits sightings; confirmed tracks are the obstacles. Free space where a track
// should be seen (a laser beam or a sonar cone passing through its near surface) counts
// as a miss; a track with max_misses misses in a row is forgotten, as is an unconfirmed
// track not seen for tentative_timeout_s.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <vector>

#include "nav_tangent/geometry.h"

namespace nav_tangent {

struct DetectorOptions {
  /// The room's walls (an axis-aligned rectangle in the map frame). Hits near them are
  /// walls, not obstacles; with has_room false every hit counts.
  bool has_room = false;
  double room_x_min_m = 0.0, room_y_min_m = 0.0, room_x_max_m = 0.0, room_y_max_m = 0.0;
  double wall_margin_m = 0.10;
  /// Obstacles known in advance (the planner has them): hits within wall_margin_m of
  /// their surface are theirs, not new obstacles.
  std::vector<Circle> known_obstacles;

  double cluster_gap_m = 0.10;  ///< neighbouring laser hits further apart: a new cluster
  int min_cluster_points = 3;
  double laser_max_range_m = 6.0;  ///< laser hits beyond are ignored (too sparse to fit)
  double laser_sigma_m = 0.01;
  double sonar_sigma_m = 0.03;

  double min_radius_m = 0.05;  ///< fitted radii are clamped to [min, max]
  double max_radius_m = 0.60;
  double prior_radius_m = 0.20;  ///< before the data says otherwise (sonar-only tracks)
  double prior_radius_sigma_m = 0.15;

  double association_gate_m = 0.10;  ///< mean distance of a cluster from a track's circle
  double miss_tolerance_m = 0.15;    ///< free space this far past a track's surface: a miss
  int confirm_hits = 3;
  int max_misses = 6;
  double tentative_timeout_s = 1.0;
  size_t max_constraints = 400;  ///< per track, oldest dropped first
  /// A sighting's data is kept only when the sensor moved this far since the last kept
  /// view (or the track has little data yet): views from elsewhere pin the circle down.
  double min_view_spacing_m = 0.05;
  /// A laser hit from a view not kept is averaged into the track's nearest laser
  /// constraint within this distance instead (0: dropped), so that the noise of every
  /// scan averages out while the constraints stay few (a far, one-sided view of a small
  /// obstacle otherwise leaves its radius and range ill-determined).
  double merge_distance_m = 0.02;
  /// A track seen by sonar only is confirmed once its echoes came from transducer
  /// positions this far apart (one position leaves the bearing open across the cone).
  double min_sonar_baseline_m = 0.10;
  /// A confirmed track is published again when its circle moved or grew by this much.
  double republish_change_m = 0.005;
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const DetectorOptions& options);

struct SensorPose {
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< the sensor frame in the map frame
};

/// One laser scan; beam i points at angle_min + i * angle_increment in the sensor frame.
/// Ranges follow REP 117 (non-finite or outside [range_min, range_max]: no hit).
struct LaserScanInput {
  double stamp_s = 0.0;
  SensorPose sensor;
  double angle_min_rad = 0.0, angle_increment_rad = 0.0;
  double range_min_m = 0.0, range_max_m = 0.0;
  std::vector<float> ranges;
};

/// One ultrasonic reading: the nearest echo within a cone of full angle fov_rad about the
/// sensor's x axis. +inf: nothing up to max_range_m; -inf: too close to measure.
struct SonarInput {
  double stamp_s = 0.0;
  SensorPose sensor;
  double fov_rad = 0.0, min_range_m = 0.0, max_range_m = 0.0;
  double range_m = 0.0;
};

/// One piece of evidence for a track: |c - point| = range + rho, with a sigma. A laser
/// constraint can stand for `hits` hits averaged into it (ObstacleDetector: merged views),
/// its sigma then sigma_m / sqrt(hits).
struct RangeConstraint {
  Eigen::Vector2d point;
  double range_m;
  double sigma_m;
  int hits = 1;
};

struct Track {
  std::uint32_t id = 0;
  Circle circle;   ///< the obstacle itself (not inflated)
  int hits = 0;    ///< sightings so far
  int misses = 0;  ///< in a row
  bool confirmed = false;
  bool from_laser = false;  ///< has at least one laser sighting
  double last_seen_s = 0.0;
  std::deque<RangeConstraint> constraints;
  Eigen::Vector2d last_view = Eigen::Vector2d::Zero();  ///< sensor at the last kept view
  int merged_sightings = 0;                             ///< sightings merged since the last refit
  int sonar_views = 0;
  Eigen::Vector2d first_sonar_view = Eigen::Vector2d::Zero();
  double sonar_baseline_m = 0.0;
  /// In [0, 1]: grows with the sightings, shrinks with the misses.
  double confidence(const DetectorOptions& o) const;
};

struct DetectorStats {
  long scans = 0, sonar_readings = 0;
  long wall_hits = 0;      ///< laser hits dropped as walls or known obstacles
  long clusters = 0;       ///< laser clusters fitted
  long rejected_fits = 0;  ///< clusters whose fit failed or left the radius bounds
  long tracks_created = 0, tracks_forgotten = 0;
  long bad_inputs = 0;  ///< readings refused (non-finite pose, bad geometry)
};

class ObstacleDetector {
 public:
  explicit ObstacleDetector(const DetectorOptions& options);

  /// Returns false (and counts a bad input) for a scan with a non-finite pose or an
  /// increment <= 0; the tracks are left as they were.
  bool addScan(const LaserScanInput& scan);
  bool addSonar(const SonarInput& reading);

  const std::vector<Track>& tracks() const { return tracks_; }
  /// The confirmed tracks, in the order they were created.
  std::vector<const Track*> obstacles() const;
  /// True once after the obstacles changed: a track confirmed or forgotten, or a circle
  /// that moved by republish_change_m since the last time this returned true.
  bool takeChanged();
  const DetectorStats& stats() const { return stats_; }
  const DetectorOptions& options() const { return options_; }

 private:
  bool inRoomInterior(const Eigen::Vector2d& p) const;
  bool onKnownObstacle(const Eigen::Vector2d& p) const;
  double wallRangeInCone(const Eigen::Vector2d& from, double axis, double half_fov) const;
  void addSighting(Track& track, const std::vector<RangeConstraint>& data, double stamp, bool laser,
                   const Eigen::Vector2d& view);
  /// Averages each laser hit of `data` into the track's nearest laser constraint within
  /// merge_distance_m (one that stands for fewer than its cap of hits); the others are
  /// dropped. True when any was merged.
  bool mergeHits(Track& track, const std::vector<RangeConstraint>& data) const;
  /// addScan (1): the scan's hits (ranges in [range_min_m, max_range_m]) inside the room and
  /// off the known obstacles (the others counted as wall hits), in the map frame, split
  /// where neighbours are more than cluster_gap_m apart; clusters of fewer than
  /// min_cluster_points dropped.
  std::vector<std::vector<Eigen::Vector2d>> clusterScan(const LaserScanInput& scan,
                                                        const Eigen::Vector2d& origin,
                                                        double max_range_m);
  /// addScan (2): the track whose circle the points lie closest to (the smallest mean
  /// |distance from the centre - radius|, under association_gate_m), or nullptr.
  Track* associateCluster(const std::vector<Eigen::Vector2d>& points);
  /// addScan (3): a new track from a cluster no track took, seen from `origin`. False (and
  /// a rejected fit counted) when the fit fails, wants max_radius_m or is concave.
  bool startLaserTrack(const std::vector<Eigen::Vector2d>& points,
                       const std::vector<RangeConstraint>& data, double stamp,
                       const Eigen::Vector2d& origin);
  /// Appends a new track on `circle` with its first sighting (laser or sonar, from `view`).
  void startTrack(const Circle& circle, const std::vector<RangeConstraint>& data, double stamp,
                  bool laser, const Eigen::Vector2d& view);
  /// addScan (4): a miss for each track not `seen` (one entry per track) whose near
  /// surface the beam towards it went past by miss_tolerance_m.
  void countMisses(const LaserScanInput& scan, const Eigen::Vector2d& origin, double max_range_m,
                   const std::vector<bool>& seen);
  void refit(Track& track) const;
  void prune(double stamp);

  DetectorOptions options_;
  std::vector<Track> tracks_;
  std::vector<Circle> published_;  ///< circles as of the last takeChanged() == true
  std::vector<std::uint32_t> published_ids_;
  std::uint32_t next_id_ = 1;
  DetectorStats stats_;
};

/// Weighted geometric circle fit on range constraints: minimises
/// sum ((|c - s_k| - r_k - rho) / sigma_k)^2 (sigma_k = sigma_m / sqrt(hits)) + ((rho - prior) /
/// prior_sigma)^2 from the initial circle `guess`, with rho kept in [min_radius, max_radius].
/// nullopt when the data cannot fix a centre (fewer than two constraints) or the iteration
/// diverges.
std::optional<Circle> fitCircle(const std::vector<RangeConstraint>& data, const Circle& guess,
                                const DetectorOptions& options);

}  // namespace nav_tangent
