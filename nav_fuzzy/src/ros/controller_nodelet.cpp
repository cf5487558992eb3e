// nav_fuzzy/ControllerNodelet: the fuzzy controller in a nodelet manager.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "controller_ros.h"

namespace nav_fuzzy {

class ControllerNodelet : public nav_ros_util::WrapperNodelet<ControllerRos> {};

}  // namespace nav_fuzzy

PLUGINLIB_EXPORT_CLASS(nav_fuzzy::ControllerNodelet, nodelet::Nodelet)
