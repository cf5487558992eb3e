// nav_drivers/Nav200DriverNodelet: the thin nodelet around Nav200DriverRos.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "nav200_driver_ros.h"

namespace nav_drivers {

class Nav200DriverNodelet : public nav_ros_util::WrapperNodelet<Nav200DriverRos> {};

}  // namespace nav_drivers

PLUGINLIB_EXPORT_CLASS(nav_drivers::Nav200DriverNodelet, nodelet::Nodelet)
