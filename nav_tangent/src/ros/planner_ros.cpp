#include "planner_ros.h"

#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_world/world.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cmath>

#include "conversions.h"

namespace nav_tangent {
namespace {

constexpr char kTag[] = "TANGENT";

bool finite(double v) { return std::isfinite(v); }

visualization_msgs::Marker circleMarker(const Circle& c, int id, const std::string& ns,
                                        const std::string& frame, float r, float g, float b,
                                        float a) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::CYLINDER;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.position = toMsg(c.center);
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = 2.0 * c.radius;
  m.scale.z = 0.05;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  return m;
}

}  // namespace

PlannerRosOptions PlannerRos::loadOptions(const ros::NodeHandle& private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "TANGENT_PARAM");
  PlannerRosOptions o;
  auto& pl = o.planner;
  const std::string method = p.text("method", "exact", {"exact", "paper"});
  pl.method = method == "exact" ? Method::kExact : Method::kPaper;
  pl.clearance_margin_m = p.number("clearance_margin_m", pl.clearance_margin_m, 0.0, 1.0);
  pl.start_inside_tolerance_m =
      p.number("start_inside_tolerance_m", pl.start_inside_tolerance_m, 0.0, 0.5);
  pl.paper_max_corners = p.integer("paper_max_corners", pl.paper_max_corners, 1, 10000);
  o.map_frame = p.text("map_frame", o.map_frame);
  o.path_spacing_m = p.number("path_spacing_m", o.path_spacing_m, 0.001, 0.02);
  o.transform_timeout_s = p.number("transform_timeout_s", o.transform_timeout_s, 0.0, 10.0);
  o.world_file = p.text("world_file", "");
  o.route_from_world = p.boolean("route_from_world", o.route_from_world);
  o.obstacles_max_age_s = p.number("obstacles_max_age_s", o.obstacles_max_age_s, 0.0, 60.0);
  o.heading_continuous = p.boolean("heading_continuous", o.heading_continuous);
  p.rejectUnknown();
  if (o.world_file.empty()) {
    throw nav_ros_util::ParamError(
        "TANGENT_PARAM: parameter world_file is required (the robot's radius, the room, the "
        "known obstacles)");
  }
  {
    using namespace nav_world;
    const World w = loadWorld(o.world_file, kRobot | kRoom | kObstacles | kGoal | kStart,
                              kRoom | kGoal | kStart);
    // r_R: the world file's robot section, nowhere else.
    pl.robot_radius_m = w.robot.radius_m;
    o.braking_decel_mps2 = w.robot.max_wheel_accel_mps2;
    o.max_speed_mps = w.robot.max_wheel_speed_mps;
    for (const auto& ob : w.obstacles) {
      if (ob.known) o.known_obstacles.push_back(Circle{ob.center_m, ob.radius_m});
    }
    if (w.has(kRoom)) {
      o.planner.room_xmin_ymin_xmax_ymax = {w.room.x_min_m, w.room.y_min_m, w.room.x_max_m,
                                            w.room.y_max_m};
    }
    o.world_route = w.route;
  }
  if (o.route_from_world && o.world_route.empty()) {
    throw nav_ros_util::ParamError(
        "TANGENT_PARAM: route_from_world needs a world_file with a goal or route");
  }
  o.planner.validate();
  return o;
}

PlannerRos::PlannerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : options_(loadOptions(private_nh)),
      nh_(nh),
      tf_listener_(tf_buffer_),
      diagnostics_(nh, private_nh),
      replanner_(options_.planner),
      motion_(options_.max_speed_mps) {
  if (options_.heading_continuous) replanner_.setBrakingDeceleration(options_.braking_decel_mps2);
  replanner_.setObstacles(options_.known_obstacles);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("plan_markers", 1, true);
  subs_.push_back(nh_.subscribe("pose", 10, &PlannerRos::onPose, this));
  subs_.push_back(nh_.subscribe("move_base_simple/goal", 1, &PlannerRos::onGoal, this));
  subs_.push_back(nh_.subscribe("route", 1, &PlannerRos::onRoute, this));
  subs_.push_back(nh_.subscribe("obstacles", 10, &PlannerRos::onObstacles, this));
  diagnostics_.setHardwareID("nav_tangent");
  diagnostics_.add("planner", this, &PlannerRos::diagnose);
  diagnostics_timer_ = nh_.createTimer(
      ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.force_update(); });
  ROS_INFO("%s: planner up (%s method, robot radius %.3f m, %zu known obstacles)", kTag,
           options_.planner.method == Method::kExact ? "exact" : "paper",
           options_.planner.robot_radius_m, options_.known_obstacles.size());
}

void PlannerRos::onPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  const auto& p = msg.pose.pose.position;
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg.header.frame_id != options_.map_frame) {
    ++rejected_inputs_;
    ROS_WARN_THROTTLE(5.0, "%s_BAD_POSE: pose in frame '%s', expected '%s'; ignored", kTag,
                      msg.header.frame_id.c_str(), options_.map_frame.c_str());
    return;
  }
  if (!finite(p.x) || !finite(p.y)) {
    ++rejected_inputs_;
    ROS_WARN_THROTTLE(5.0, "%s_BAD_POSE: pose is not finite; ignored", kTag);
    return;
  }
  const bool first = !robot_;
  robot_ = toEigen(p);
  pose_stamp_ = msg.header.stamp;
  const double heading = nav_ros_util::yawOf(msg.pose.pose.orientation);
  const MotionTracker::Motion motion = motion_.update(msg.header.stamp.toSec(), *robot_, heading);
  replanner_.updateRobot(*robot_, heading, motion.speed_mps);
  if (motion.jumped && replanner_.hasPlan() && !first) {
    // The plan in force now starts where the robot is not: the way back to it was never
    // checked against the collision circles (a kidnapped robot drove back through one).
    const double off = replanner_.result().path.clearance({Circle{*robot_, 0.0}});
    if (off > MotionTracker::kJumpM) {
      const std::string why =
          "the pose jumped " + std::to_string(off) + " m off the plan: replanned from there";
      startRoute(replanner_.remainingRoute(), why);
      return;
    }
  }
  if (!pending_route_.empty()) {
    auto route = std::move(pending_route_);
    pending_route_.clear();
    startRoute(route, "goal received before the first pose");
  } else if (first && options_.route_from_world && !world_route_started_) {
    world_route_started_ = true;
    startRoute(options_.world_route, "route of the world file");
  } else if (replanner_.hasPlan() && !withheld_ && detectionBlind()) {
    publishPlan();  // detection went quiet: stop
  }
}

bool PlannerRos::detectionBlind() const {
  if (options_.obstacles_max_age_s <= 0.0) return false;
  return obstacles_stamp_.isZero() ||
         (pose_stamp_ - obstacles_stamp_).toSec() > options_.obstacles_max_age_s;
}

std::optional<Eigen::Vector2d> PlannerRos::toMap(const geometry_msgs::PoseStamped& msg) {
  const auto& p = msg.pose.position;
  if (!finite(p.x) || !finite(p.y) || !finite(p.z)) {
    ROS_ERROR("%s_BAD_GOAL: goal is not finite; ignored", kTag);
    return std::nullopt;
  }
  if (msg.header.frame_id.empty() || msg.header.frame_id == options_.map_frame) {
    return toEigen(p);
  }
  try {
    geometry_msgs::PoseStamped in_map;
    tf_buffer_.transform(msg, in_map, options_.map_frame,
                         ros::Duration(options_.transform_timeout_s));
    return toEigen(in_map.pose.position);
  } catch (const tf2::TransformException& e) {
    ROS_ERROR("%s_BAD_GOAL: cannot transform the goal from '%s' to '%s': %s; ignored", kTag,
              msg.header.frame_id.c_str(), options_.map_frame.c_str(), e.what());
    return std::nullopt;
  }
}

void PlannerRos::onGoal(const geometry_msgs::PoseStamped& msg) {
  const auto goal = toMap(msg);  // may wait for tf: outside the lock
  std::lock_guard<std::mutex> lock(mutex_);
  if (!goal) {
    ++rejected_inputs_;
    return;
  }
  startRoute({*goal}, "goal");
}

void PlannerRos::onRoute(const nav_msgs::Path& msg) {
  std::vector<Eigen::Vector2d> route;
  for (const auto& pose : msg.poses) {
    geometry_msgs::PoseStamped p = pose;
    if (p.header.frame_id.empty()) p.header = msg.header;
    const auto point = toMap(p);
    if (!point) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++rejected_inputs_;
      return;
    }
    route.push_back(*point);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (route.empty()) {
    ++rejected_inputs_;
    ROS_ERROR("%s_BAD_ROUTE: empty route; ignored", kTag);
    return;
  }
  startRoute(route, "route");
}

void PlannerRos::onObstacles(const nav_stack_msgs::CircleObstacleArray& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg.header.frame_id != options_.map_frame) {
    ++rejected_inputs_;
    ROS_WARN_THROTTLE(5.0, "%s_BAD_OBSTACLES: obstacles in frame '%s', expected '%s'; ignored",
                      kTag, msg.header.frame_id.c_str(), options_.map_frame.c_str());
    return;
  }
  std::vector<Circle> sensed;
  for (const auto& c : toCircles(msg)) {
    if (!finite(c.center.x()) || !finite(c.center.y()) || !finite(c.radius) || c.radius <= 0.0) {
      ++rejected_inputs_;
      ROS_WARN_THROTTLE(5.0, "%s_BAD_OBSTACLES: obstacle with a bad centre or radius; dropped",
                        kTag);
      continue;
    }
    sensed.push_back(c);
  }
  if (msg.header.stamp > obstacles_stamp_) obstacles_stamp_ = msg.header.stamp;  // 0: none yet
  sensed_obstacles_ = sensed;
  std::vector<Circle> all = options_.known_obstacles;
  all.insert(all.end(), sensed.begin(), sensed.end());
  const auto t0 = std::chrono::steady_clock::now();
  if (replanner_.setObstacles(all)) {
    last_plan_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++plans_;
    const auto& r = replanner_.result();
    if (r.ok()) {
      ROS_INFO("%s: replanned around %zu obstacles: %.3f m (lead-in %.3f m) in %.3f ms", kTag,
               all.size(), r.path.length(), replanner_.leadIn(), last_plan_ms_);
    } else {
      ROS_ERROR("%s: %s: %s; stopping", kTag, toString(r.status), r.message.c_str());
    }
    publishPlan();
  } else if (withheld_ && !detectionBlind() && replanner_.hasPlan()) {
    startRoute(replanner_.remainingRoute(), "obstacle detection reports: plan released");
  }
}

void PlannerRos::startRoute(const std::vector<Eigen::Vector2d>& route, const std::string& why) {
  if (!robot_) {
    pending_route_ = route;
    ROS_WARN("%s: %s received before any pose on /pose; planning when one arrives", kTag,
             why.c_str());
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto& r = replanner_.setRoute(*robot_, route);
  last_plan_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++plans_;
  if (r.ok()) {
    ROS_INFO("%s: %s: %zu point(s), path %.3f m planned in %.3f ms", kTag, why.c_str(),
             route.size(), r.path.length(), last_plan_ms_);
  } else {
    ROS_ERROR("%s: %s: %s: %s; stopping", kTag, why.c_str(), toString(r.status), r.message.c_str());
  }
  publishPlan();
}

void PlannerRos::publishPlan() {
  const auto& r = replanner_.result();
  const bool blind = detectionBlind();
  if (blind && !withheld_) {
    const std::string why = obstacles_stamp_.isZero()
                                ? std::string("obstacle detection has not placed a reading yet")
                                : "no obstacle report for " +
                                      std::to_string((pose_stamp_ - obstacles_stamp_).toSec()) +
                                      " s";
    ROS_WARN(
        "%s_DETECTION_BLIND: %s; the plan is withheld (the robot waits) until obstacle "
        "detection reports again",
        kTag, why.c_str());
  }
  withheld_ = blind;
  nav_msgs::Path path;
  path.header.frame_id = options_.map_frame;
  if (r.ok() && !blind) path = toMsg(r.path, options_.path_spacing_m, options_.map_frame);
  // Stamped with the pose it was planned from (the clock may be coarser than the poses).
  path.header.stamp = pose_stamp_.isZero() ? ros::Time::now() : pose_stamp_;
  plan_pub_.publish(path);

  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header.frame_id = options_.map_frame;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  const auto& o = options_.planner;
  const auto& obstacles = replanner_.obstacles();
  const auto inflated = inflate(obstacles, o.robot_radius_m + o.clearance_margin_m);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    markers.markers.push_back(circleMarker(inflated[i], static_cast<int>(i), "inflated",
                                           options_.map_frame, 1.0f, 0.6f, 0.0f, 0.3f));
    markers.markers.push_back(circleMarker(obstacles[i], static_cast<int>(i), "obstacles",
                                           options_.map_frame, 0.8f, 0.1f, 0.1f, 0.9f));
  }
  visualization_msgs::Marker points;
  points.header.frame_id = options_.map_frame;
  points.ns = "tangent_points";
  points.type = visualization_msgs::Marker::SPHERE_LIST;
  points.pose.orientation.w = 1.0;
  points.scale.x = points.scale.y = points.scale.z = 0.05;
  points.color.g = 0.8f;
  points.color.b = 1.0f;
  points.color.a = 1.0f;
  if (r.ok()) {
    for (const auto& s : r.path.segments) points.points.push_back(toMsg(s.end));
  }
  markers.markers.push_back(points);
  marker_pub_.publish(markers);
}

void PlannerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& r = replanner_.result();
  if (plans_ == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   robot_ ? "waiting for a goal" : "waiting for a pose");
  } else if (withheld_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   "plan withheld: obstacle detection is not reporting");
  } else if (r.ok()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "following a plan");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, toString(r.status));
    status.add("reason", r.message);
  }
  status.add("plans", plans_);
  status.add("replans", replanner_.replans());
  status.add("obstacles", replanner_.obstacles().size());
  status.add("path_length_m", r.ok() ? r.path.length() : 0.0);
  status.add("progress_m", replanner_.progress());
  status.add("lead_in_m", replanner_.leadIn());
  status.add("last_plan_ms", last_plan_ms_);
  status.add("rejected_inputs", rejected_inputs_);
  if (options_.obstacles_max_age_s > 0.0) {
    status.add("obstacles_age_s",
               obstacles_stamp_.isZero() ? -1.0 : (pose_stamp_ - obstacles_stamp_).toSec());
  }
}

}  // namespace nav_tangent
