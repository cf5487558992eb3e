#include "localizer_ros.h"

#include <cstdio>
#include <string>

#include "conversions.h"

namespace nav_kalman {
namespace {
constexpr char kTag[] = "KALMAN";
constexpr size_t kMatchBuffer = 200;  ///< stamps kept to pair /joint_states with /odom

template <typename Map>
void keepNewest(Map* m) {
  while (m->size() > kMatchBuffer) m->erase(m->begin());
}
}  // namespace

LocalizerRos::LocalizerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh), diagnostics_(nh, private_nh) {
  pipeline_ = std::make_unique<LocalizerPipeline>(loadOptions(private_nh));
  const auto& o = pipeline_->options();
  publish_tf_ = o.publish_tf;
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 2000);
  predicted_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose_predicted", 2000);
  subs_.push_back(nh_.subscribe("joint_states", 100, &LocalizerRos::onJointState, this));
  subs_.push_back(nh_.subscribe("odom", 100, &LocalizerRos::onOdom, this));
  subs_.push_back(
      nh_.subscribe<nav_stack_msgs::ReflectorScan>("nav200/reflectors", 20, [this](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        pipeline_->onScan(*m);
      }));
  subs_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "nav200/pose", 20, [this](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        pipeline_->onNav200Pose(*m);
      }));
  subs_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "initialpose", 1, [this](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        ROS_INFO("%s: initial pose (%.3f, %.3f) from /initialpose", kTag, m->pose.pose.position.x,
                 m->pose.pose.position.y);
        pipeline_->onInitialPose(*m);
      }));
  diagnostics_.setHardwareID("nav_kalman");
  diagnostics_.add("localizer", this, &LocalizerRos::diagnose);
  diagnostics_.add("reflector map", this, &LocalizerRos::diagnoseMap);
  diagnostics_timer_ = nh_.createTimer(
      ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.force_update(); });
  ROS_INFO("%s: localizer up: %zu reflectors, NAV200 at (%.3f, %.3f, %.3f) in base_link", kTag,
           o.localizer.reflectors.size(), o.localizer.mount.x_m, o.localizer.mount.y_m,
           o.localizer.mount.yaw_rad);
}

void LocalizerRos::onJointState(const sensor_msgs::JointState& msg) {
  std::optional<LocalizerPipeline::Output> out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const long problems_before = pipeline_->rejectedMessages();
    out = pipeline_->onJointState(msg);
    if (pipeline_->rejectedMessages() != problems_before) {
      ROS_WARN_THROTTLE(5.0, "%s: %s", kTag, pipeline_->lastProblem().c_str());
    }
    // Recoveries (a jump, an overruled 2D Pose Estimate) each, ambiguity now and then.
    const auto& s = pipeline_->localizer().stats();
    if (s.recoveries != logged_recoveries_) {
      logged_recoveries_ = s.recoveries;
      ROS_WARN("%s: %s", kTag, s.last_problem.c_str());
    }
    if (s.ambiguous_poses != logged_ambiguous_) {
      logged_ambiguous_ = s.ambiguous_poses;
      ROS_WARN_THROTTLE(5.0, "%s: %s", kTag, s.last_problem.c_str());
    }
    if (out) {
      filtered_by_stamp_[msg.header.stamp] = toPose3(out->pose.pose.pose);
      keepNewest(&filtered_by_stamp_);
      publishTransformIfMatched(msg.header.stamp);
    }
  }
  if (out) {
    // The prediction first: a controller that steps on /pose then has this instant's.
    predicted_pub_.publish(out->predicted);
    pose_pub_.publish(out->pose);
  }
}

void LocalizerRos::onOdom(const nav_msgs::Odometry& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  odom_by_stamp_[msg.header.stamp] = msg.pose.pose;
  keepNewest(&odom_by_stamp_);
  publishTransformIfMatched(msg.header.stamp);
}

void LocalizerRos::publishTransformIfMatched(const ros::Time& stamp) {
  // map->odom needs odom->base_link at the filter's stamp: /odom and /joint_states come
  // from the same base at the same instants, in either order.
  if (!publish_tf_ || stamp <= last_tf_stamp_) return;
  const auto f = filtered_by_stamp_.find(stamp);
  const auto o = odom_by_stamp_.find(stamp);
  if (f == filtered_by_stamp_.end() || o == odom_by_stamp_.end()) return;
  const auto& opt = pipeline_->options();
  tf_broadcaster_.sendTransform(
      mapToOdom(f->second, o->second, stamp, opt.map_frame, opt.odom_frame));
  last_tf_stamp_ = stamp;
}

void LocalizerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& loc = pipeline_->localizer();
  const auto& s = loc.stats();
  if (!loc.initialized()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   s.ambiguous_candidates.empty()
                       ? "not initialised: waiting for 3 reflectors or /initialpose"
                       : "not initialised: several poses explain the reflectors (symmetric "
                         "layout?), waiting for more scans or /initialpose");
  } else {
    const StateMatrix P = loc.reportedCovariance();
    const double sigma = std::sqrt(std::max(P(0, 0), P(1, 1)));
    status.summary(sigma < 0.05 ? diagnostic_msgs::DiagnosticStatus::OK
                                : diagnostic_msgs::DiagnosticStatus::WARN,
                   loc.lost()          ? "lost: the reflectors disagree with the estimate"
                   : loc.unconfirmed() ? "unconfirmed: another pose explains the reflectors as "
                                         "well (taken the one nearest the estimate)"
                   : sigma < 0.05      ? "localized"
                                       : "position uncertain");
    status.add("sigma_xy_m", sigma);
    status.add("sigma_theta_deg", std::sqrt(P(2, 2)) * 180.0 / M_PI);
  }
  status.add("scans", s.scans);
  status.add("observations", s.observations);
  status.add("accepted", s.accepted);
  status.add("rejected_gate", s.rejected_gate);
  status.add("unassociated", s.unassociated);
  status.add("ambiguous", s.ambiguous);
  status.add("unknown_id", s.unknown_id);
  status.add("nav200_poses_accepted", s.poses_accepted);
  status.add("nav200_poses_rejected", s.poses_rejected);
  status.add("stale", s.stale);
  status.add("out_of_order", s.out_of_order);
  status.add("invalid", s.invalid + pipeline_->rejectedMessages());
  status.add("recoveries", s.recoveries);
  status.add("nav200_pose_recoveries", s.pose_recoveries);
  status.add("global_matches", s.global_matches);
  status.add("ambiguous_poses", s.ambiguous_poses);
  status.add("ambiguous_poses_decided_by_estimate", s.prior_resolved);
  status.add("unconfirmed_poses_confirmed", s.confirmed);
  for (size_t k = 0; k < s.ambiguous_candidates.size(); ++k) {
    const auto& c = s.ambiguous_candidates[k];
    char text[96];
    std::snprintf(text, sizeof text, "%.3f %.3f %.1f deg", c.x(), c.y(), c(2) * 180.0 / M_PI);
    status.add("candidate_" + std::to_string(k + 1), std::string(text));
  }
  status.add("last_innovation_range_m", s.last_innovation_range_m);
  status.add("last_innovation_bearing_deg", s.last_innovation_bearing_rad * 180.0 / M_PI);
  status.add("last_problem", s.last_problem.empty() ? pipeline_->lastProblem() : s.last_problem);
}

void LocalizerRos::diagnoseMap(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& loc = pipeline_->localizer();
  const auto& health = loc.mapHealth();
  const auto problems = health.problems(loc.time());
  if (loc.stats().scans == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   "no reflector scans (a positioning-mode NAV200): the map is not watched");
  } else if (problems.empty()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "every reflector where the map has it");
  } else {
    std::string text = problems.front();
    if (problems.size() > 1) text += " (and " + std::to_string(problems.size() - 1) + " more)";
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, text);
  }
  for (size_t k = 0; k < problems.size(); ++k)
    status.add("problem_" + std::to_string(k + 1), problems[k]);
  for (const auto& [id, h] : health.reflectors()) {
    char text[120];
    const char* state = h.state == ReflectorHealth::State::kMoved     ? "moved"
                        : h.state == ReflectorHealth::State::kMissing ? "missing"
                                                                      : "ok";
    std::snprintf(text, sizeof text, "%s, offset %.1f mm, %.0f observations lately", state,
                  1000.0 * h.offset.norm(), h.observations);
    status.add("reflector_" + std::to_string(id), std::string(text));
  }
  status.add("excluded_observations", loc.stats().excluded_moved);
}

}  // namespace nav_kalman
