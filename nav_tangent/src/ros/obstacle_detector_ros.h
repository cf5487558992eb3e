// The ROS side of obstacle detection: /scan (sensor_msgs/LaserScan) and /sonar
// (sensor_msgs/Range, one frame per transducer) in, each placed in the map frame by tf at
// its own stamp (map -> sensor frame, through map -> odom -> base_link -> sensor);
// /obstacles (nav_stack_msgs/CircleObstacleArray, latched), /obstacle_markers and
// diagnostics out. No detection math here: it converts, puts the two streams into the
// order of their stamps (ReadingSequencer) and calls ObstacleDetector.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <nav_ros_util/ros/diagnostics.h>
#include <nav_world/common.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "nav_tangent/obstacle_detector.h"
#include "nav_tangent/reading_sequencer.h"

namespace nav_tangent {

struct DetectorRosOptions {
  DetectorOptions detector;
  std::string map_frame = nav_world::frames::kMap;
  std::string world_file;  ///< optional: the room's walls and the known obstacles
  bool use_laser = true;
  bool use_sonar = true;
  double stale_after_s = 1.0;  ///< diagnostics warn when no reading came for this long
  /// /obstacles at least this often (s of reading time), changed or not: the heartbeat
  /// by which the planner knows detection is looking.
  double report_period_s = 0.1;
  /// A reading waits at most this long (s of reading time) for the other sensor to come
  /// up to its stamp, so that the detector takes both in the order of their stamps.
  double reorder_window_s = 0.02;
};

class ObstacleDetectorRos {
 public:
  /// Reads parameters from private_nh (throws nav_ros_util::ParamError or
  /// nav_world::WorldError naming the problem), then subscribes and advertises.
  ObstacleDetectorRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

 private:
  static DetectorRosOptions loadOptions(const ros::NodeHandle& private_nh);
  std::optional<SensorPose> sensorPose(const std::string& frame, const ros::Time& stamp);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onSonar(const sensor_msgs::Range::ConstPtr& msg);
  /// A reading placed in the map, waiting for its turn: its exact stamp and frame (for
  /// /obstacles' stamp and the warnings) beside the detector's input.
  struct Placed {
    ros::Time stamp;
    std::string frame;
    std::variant<LaserScanInput, SonarInput> input;
  };
  /// Hands the readings now due to the detector, oldest first (mutex_ held).
  void process(int stream, Placed reading);
  /// Publishes /obstacles when they changed or report_period_s after the last report.
  void report(const ros::Time& stamp);
  /// rviz markers of every track (confirmed and tentative), replacing the previous set.
  visualization_msgs::MarkerArray markers(const std_msgs::Header& header) const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  DetectorRosOptions options_;
  ros::NodeHandle nh_;
  // Declared before everything that calls back into this object, so destroyed after it.
  std::mutex mutex_;  ///< guards detector_ and the counters below
  ObstacleDetector detector_;
  ReadingSequencer<Placed> sequencer_;  ///< streams: the laser (if used), then the sonar
  int laser_stream_ = -1, sonar_stream_ = -1;
  ros::Time last_reading_;
  ros::Time last_report_;  ///< stamp of the last /obstacles
  long tf_failures_ = 0;
  long rejected_inputs_ = 0;
  long published_ = 0;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  // Readings wait in the filters until tf can place them (never blocking a thread).
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  message_filters::Subscriber<sensor_msgs::Range> sonar_sub_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::LaserScan>> scan_filter_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::Range>> sonar_filter_;
  ros::Publisher obstacles_pub_;
  ros::Publisher marker_pub_;
  nav_ros_util::DiagnosticUpdater diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace nav_tangent
