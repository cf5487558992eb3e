// nav_kalman/LocalizerNodelet: the EKF localizer in a nodelet manager.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "localizer_ros.h"

namespace nav_kalman {

class LocalizerNodelet : public nav_ros_util::WrapperNodelet<LocalizerRos> {};

}  // namespace nav_kalman

PLUGINLIB_EXPORT_CLASS(nav_kalman::LocalizerNodelet, nodelet::Nodelet)
