#include "obstacle_detector_ros.h"

#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <nav_world/common.h>
#include <nav_world/world.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "conversions.h"

namespace nav_tangent {
namespace {

constexpr char kTag[] = "OBSTACLES";

}  // namespace

DetectorRosOptions ObstacleDetectorRos::loadOptions(const ros::NodeHandle& private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "OBSTACLES_PARAM");
  DetectorRosOptions o;
  DetectorOptions& d = o.detector;
  o.map_frame = p.text("map_frame", o.map_frame);
  o.world_file = p.text("world_file", "");
  o.use_laser = p.boolean("use_laser", true);
  o.use_sonar = p.boolean("use_sonar", true);
  o.stale_after_s = p.number("stale_after_s", 1.0, 0.01, 60.0);
  o.report_period_s = p.number("report_period_s", o.report_period_s, 0.01, 10.0);
  o.reorder_window_s = p.number("reorder_window_s", o.reorder_window_s, 0.0, 1.0);
  d.wall_margin_m = p.number("wall_margin_m", d.wall_margin_m, 0.0, 1.0);
  d.cluster_gap_m = p.number("cluster_gap_m", d.cluster_gap_m, 0.01, 1.0);
  d.min_cluster_points = p.integer("min_cluster_points", d.min_cluster_points, 3, 1000);
  d.laser_max_range_m = p.number("laser_max_range_m", d.laser_max_range_m, 0.1, 80.0);
  d.laser_sigma_m = p.number("laser_sigma_m", d.laser_sigma_m, 0.0001, 1.0);
  d.sonar_sigma_m = p.number("sonar_sigma_m", d.sonar_sigma_m, 0.0001, 1.0);
  d.min_radius_m = p.number("min_radius_m", d.min_radius_m, 0.001, 5.0);
  d.max_radius_m = p.number("max_radius_m", d.max_radius_m, 0.002, 10.0);
  d.prior_radius_m = p.number("prior_radius_m", d.prior_radius_m, 0.001, 10.0);
  d.prior_radius_sigma_m = p.number("prior_radius_sigma_m", d.prior_radius_sigma_m, 0.001, 100.0);
  d.association_gate_m = p.number("association_gate_m", d.association_gate_m, 0.001, 2.0);
  d.miss_tolerance_m = p.number("miss_tolerance_m", d.miss_tolerance_m, 0.001, 2.0);
  d.confirm_hits = p.integer("confirm_hits", d.confirm_hits, 1, 1000);
  d.max_misses = p.integer("max_misses", d.max_misses, 1, 10000);
  d.tentative_timeout_s = p.number("tentative_timeout_s", d.tentative_timeout_s, 0.01, 600.0);
  d.max_constraints = static_cast<size_t>(
      p.integer("max_constraints", static_cast<int>(d.max_constraints), 3, 100000));
  d.min_view_spacing_m = p.number("min_view_spacing_m", d.min_view_spacing_m, 0.0, 10.0);
  d.merge_distance_m = p.number("merge_distance_m", d.merge_distance_m, 0.0, 1.0);
  d.min_sonar_baseline_m = p.number("min_sonar_baseline_m", d.min_sonar_baseline_m, 0.0, 10.0);
  d.republish_change_m = p.number("republish_change_m", d.republish_change_m, 0.0, 1.0);
  p.rejectUnknown();
  if (!o.world_file.empty()) {
    using namespace nav_world;
    const World w = loadWorld(o.world_file, kRoom | kObstacles, kObstacles);
    d.has_room = true;
    d.room_x_min_m = w.room.x_min_m;
    d.room_y_min_m = w.room.y_min_m;
    d.room_x_max_m = w.room.x_max_m;
    d.room_y_max_m = w.room.y_max_m;
    for (const auto& ob : w.obstacles)
      if (ob.known) d.known_obstacles.push_back(Circle{ob.center_m, ob.radius_m});
  }
  if (!o.use_laser && !o.use_sonar)
    throw nav_ros_util::ParamError("OBSTACLES_PARAM: use_laser and use_sonar are both false");
  try {
    validate(d);
  } catch (const std::invalid_argument& e) {
    throw nav_ros_util::ParamError(std::string("OBSTACLES_PARAM: ") + e.what());
  }
  return o;
}

ObstacleDetectorRos::ObstacleDetectorRos(const ros::NodeHandle& nh,
                                         const ros::NodeHandle& private_nh)
    : options_(loadOptions(private_nh)),
      nh_(nh),
      detector_(options_.detector),
      sequencer_((options_.use_laser ? 1 : 0) + (options_.use_sonar ? 1 : 0),
                 options_.reorder_window_s),
      laser_stream_(options_.use_laser ? 0 : -1),
      sonar_stream_(options_.use_sonar ? (options_.use_laser ? 1 : 0) : -1),
      tf_listener_(tf_buffer_),
      diagnostics_(nh, private_nh) {
  obstacles_pub_ = nh_.advertise<nav_stack_msgs::CircleObstacleArray>("obstacles", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("obstacle_markers", 1, true);
  const auto failed = [this](const std::string& frame,
                             tf2_ros::filter_failure_reasons::FilterFailureReason) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++tf_failures_;
    ROS_WARN_THROTTLE(5.0, "%s_NO_TF: no transform %s -> %s at a reading's stamp; reading dropped",
                      kTag, options_.map_frame.c_str(), frame.c_str());
  };
  if (options_.use_laser) {
    scan_sub_.subscribe(nh_, "scan", 20);
    scan_filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::LaserScan>>(
        scan_sub_, tf_buffer_, options_.map_frame, 20, nh_);
    scan_filter_->registerCallback(&ObstacleDetectorRos::onScan, this);
    scan_filter_->registerFailureCallback(
        [failed](const sensor_msgs::LaserScan::ConstPtr& m,
                 tf2_ros::filter_failure_reasons::FilterFailureReason r) {
          failed(m->header.frame_id, r);
        });
  }
  if (options_.use_sonar) {
    sonar_sub_.subscribe(nh_, "sonar", 100);
    sonar_filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::Range>>(
        sonar_sub_, tf_buffer_, options_.map_frame, 200, nh_);
    sonar_filter_->registerCallback(&ObstacleDetectorRos::onSonar, this);
    sonar_filter_->registerFailureCallback(
        [failed](const sensor_msgs::Range::ConstPtr& m,
                 tf2_ros::filter_failure_reasons::FilterFailureReason r) {
          failed(m->header.frame_id, r);
        });
  }
  diagnostics_.setHardwareID("nav_tangent");
  diagnostics_.add("obstacle detection", this, &ObstacleDetectorRos::diagnose);
  diagnostics_timer_ = nh_.createTimer(
      ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.force_update(); });
  // Nothing found yet is news too: the planner starts from an empty list, stamped zero
  // (no reading yet: a planner that waits for detection keeps waiting).
  nav_stack_msgs::CircleObstacleArray none = toMsg(std::vector<Circle>{}, options_.map_frame);
  none.header.stamp = ros::Time();
  obstacles_pub_.publish(none);
  ROS_INFO("%s: obstacle detection up (%s%s%s, %s, %zu known obstacles)", kTag,
           options_.use_laser ? "laser" : "", options_.use_laser && options_.use_sonar ? " + " : "",
           options_.use_sonar ? "sonar" : "",
           options_.detector.has_room ? "walls from the world" : "no walls",
           options_.detector.known_obstacles.size());
}

std::optional<SensorPose> ObstacleDetectorRos::sensorPose(const std::string& frame,
                                                          const ros::Time& stamp) {
  try {
    const auto t = tf_buffer_.lookupTransform(options_.map_frame, frame, stamp);
    return SensorPose{t.transform.translation.x, t.transform.translation.y,
                      nav_ros_util::yawOf(t.transform.rotation)};
  } catch (const tf2::TransformException& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++tf_failures_;
    ROS_WARN_THROTTLE(5.0, "%s_NO_TF: %s; reading dropped", kTag, e.what());
    return std::nullopt;
  }
}

void ObstacleDetectorRos::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const auto pose = sensorPose(msg->header.frame_id, msg->header.stamp);
  if (!pose) return;
  LaserScanInput in;
  in.stamp_s = msg->header.stamp.toSec();
  in.sensor = *pose;
  in.angle_min_rad = msg->angle_min;
  in.angle_increment_rad = msg->angle_increment;
  in.range_min_m = msg->range_min;
  in.range_max_m = msg->range_max;
  in.ranges = msg->ranges;
  std::lock_guard<std::mutex> lock(mutex_);
  process(laser_stream_, Placed{msg->header.stamp, msg->header.frame_id, std::move(in)});
}

void ObstacleDetectorRos::onSonar(const sensor_msgs::Range::ConstPtr& msg) {
  if (msg->radiation_type != sensor_msgs::Range::ULTRASOUND) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_inputs_;
    ROS_WARN_THROTTLE(5.0, "%s_BAD_SONAR: Range in '%s' is not ULTRASOUND; ignored", kTag,
                      msg->header.frame_id.c_str());
    return;
  }
  const auto pose = sensorPose(msg->header.frame_id, msg->header.stamp);
  if (!pose) return;
  SonarInput in;
  in.stamp_s = msg->header.stamp.toSec();
  in.sensor = *pose;
  in.fov_rad = msg->field_of_view;
  in.min_range_m = msg->min_range;
  in.max_range_m = msg->max_range;
  in.range_m = msg->range;
  std::lock_guard<std::mutex> lock(mutex_);
  process(sonar_stream_, Placed{msg->header.stamp, msg->header.frame_id, in});
}

void ObstacleDetectorRos::process(int stream, Placed reading) {
  const long restarts = sequencer_.restarts();
  const double stamp_s = reading.stamp.toSec();
  auto due = sequencer_.add(stream, stamp_s, std::move(reading));
  if (sequencer_.restarts() != restarts) {
    ROS_WARN(
        "%s_CLOCK_BACK: a reading stamped %.3f s, over %.1f s before the last one taken; "
        "the readings' order starts afresh (a bag played again, a simulator restarted?)",
        kTag, stamp_s, ReadingSequencer<Placed>::kRestartS);
  }
  for (auto& r : due) {
    if (const auto* scan = std::get_if<LaserScanInput>(&r.input)) {
      if (!detector_.addScan(*scan)) {
        ++rejected_inputs_;
        ROS_WARN_THROTTLE(5.0,
                          "%s_BAD_SCAN: scan in '%s' with a non-finite pose or bad angles; ignored",
                          kTag, r.frame.c_str());
        continue;
      }
    } else if (!detector_.addSonar(std::get<SonarInput>(r.input))) {
      ++rejected_inputs_;
      ROS_WARN_THROTTLE(5.0, "%s_BAD_SONAR: Range in '%s' with a bad cone or range; ignored", kTag,
                        r.frame.c_str());
      continue;
    }
    last_reading_ = r.stamp;
    report(r.stamp);
  }
}

void ObstacleDetectorRos::report(const ros::Time& stamp) {
  const bool changed = detector_.takeChanged();
  // Unchanged: the same list again every report_period_s, the stamp saying "still looking".
  // (A reading that came after its turn, older than the last report, is never "due".)
  const bool due =
      last_report_.isZero() || (stamp - last_report_).toSec() >= options_.report_period_s;
  if (!changed && !due) return;
  if (stamp > last_report_) last_report_ = stamp;
  nav_stack_msgs::CircleObstacleArray out;
  out.header.frame_id = options_.map_frame;
  out.header.stamp = last_report_;  // the newest reading the list accounts for
  for (const auto& t : detector_.tracks()) {
    if (!t.confirmed) continue;
    nav_stack_msgs::CircleObstacle o;
    o.center = toMsg(t.circle.center);
    o.radius = t.circle.radius;
    o.id = t.id;
    out.obstacles.push_back(o);
  }
  obstacles_pub_.publish(out);
  if (changed) marker_pub_.publish(markers(out.header));
  ++published_;
}

visualization_msgs::MarkerArray ObstacleDetectorRos::markers(const std_msgs::Header& header) const {
  // Every track: confirmed ones red, tentative ones grey, more opaque as confidence grows.
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header.frame_id = options_.map_frame;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  for (const auto& t : detector_.tracks()) {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = t.confirmed ? "obstacles" : "tentative";
    m.id = static_cast<int>(t.id);
    m.type = visualization_msgs::Marker::CYLINDER;
    m.pose.position = toMsg(t.circle.center);
    m.pose.position.z = 0.25;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 2.0 * t.circle.radius;
    m.scale.z = 0.5;
    m.color.r = t.confirmed ? 0.9f : 0.6f;
    m.color.g = t.confirmed ? 0.2f : 0.6f;
    m.color.b = t.confirmed ? 0.1f : 0.6f;
    m.color.a = static_cast<float>(0.3 + 0.6 * t.confidence(options_.detector));
    markers.markers.push_back(m);
  }
  return markers;
}

void ObstacleDetectorRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& s = detector_.stats();
  if (last_reading_.isZero()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no reading placed in the map yet");
  } else if ((ros::Time::now() - last_reading_).toSec() > options_.stale_after_s) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "readings are stale");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "detecting");
  }
  status.add("obstacles", detector_.obstacles().size());
  status.add("tracks", detector_.tracks().size());
  status.add("scans", s.scans);
  status.add("sonar_readings", s.sonar_readings);
  status.add("wall_hits", s.wall_hits);
  status.add("clusters", s.clusters);
  status.add("rejected_fits", s.rejected_fits);
  status.add("tracks_created", s.tracks_created);
  status.add("tracks_forgotten", s.tracks_forgotten);
  status.add("published", published_);
  status.add("tf_failures", tf_failures_);
  status.add("readings_out_of_order", sequencer_.late());
  status.add("readings_waiting", sequencer_.pending());
  status.add("reading_clock_restarts", sequencer_.restarts());
  status.add("rejected_inputs", rejected_inputs_ + s.bad_inputs);
}

}  // namespace nav_tangent
