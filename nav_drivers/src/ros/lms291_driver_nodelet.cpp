// nav_drivers/Lms291DriverNodelet: the thin nodelet around Lms291DriverRos.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "lms291_driver_ros.h"

namespace nav_drivers {

class Lms291DriverNodelet : public nav_ros_util::WrapperNodelet<Lms291DriverRos> {};

}  // namespace nav_drivers

PLUGINLIB_EXPORT_CLASS(nav_drivers::Lms291DriverNodelet, nodelet::Nodelet)
