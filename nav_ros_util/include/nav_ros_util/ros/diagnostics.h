// A diagnostic_updater::Updater whose /diagnostics keeps every nodelet's status.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

namespace nav_ros_util {

/// How many /diagnostics messages a slow subscriber may fall behind before the oldest is
/// dropped. A manager running the whole stack has 4-7 updaters at 1 Hz: 100 is some 14 s
/// of them on the robot, and half a wall second in a headless run at 25x real time.
inline constexpr uint32_t kDiagnosticsQueueSize = 100;

namespace detail {

/// Advertises /diagnostics with a deep queue before the Updater does. The nodelets of one
/// manager share the process's one /diagnostics publication, and the first advertise sets
/// its queue; diagnostic_updater's is 1. On sim time every nodelet's 1 Hz update comes at
/// the same instant, and with a queue of 1 a subscriber that is a moment slow (rosbag under
/// load, a remote rqt_robot_monitor) got only the last nodelet's status of the burst.
struct DiagnosticsPublication {
  explicit DiagnosticsPublication(ros::NodeHandle nh)
      : publisher(nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics",
                                                                 kDiagnosticsQueueSize)) {}
  ros::Publisher publisher;
};

}  // namespace detail

/// The stack's diagnostic_updater::Updater: the same interface, the same /diagnostics
/// topic, a queue of kDiagnosticsQueueSize. (If a nodelet from another stack in the same
/// manager advertised /diagnostics first, its queue size stays.)
///
/// The nodelets call force_update() from a timer of their own, which sets the rate.
/// update() would skip a tick whenever the timer fired sooner after its tick than the time
/// before: it publishes only once `now` has reached the last update's `now` + 1 s.
///
/// Held by value: diagnostic_updater::Updater has no virtual destructor, so a
/// DiagnosticUpdater must not be deleted through a pointer to it (hence `final`).
class DiagnosticUpdater final : private detail::DiagnosticsPublication,
                                public diagnostic_updater::Updater {
 public:
  DiagnosticUpdater(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
      : detail::DiagnosticsPublication(nh), diagnostic_updater::Updater(nh, private_nh) {}
};

}  // namespace nav_ros_util
