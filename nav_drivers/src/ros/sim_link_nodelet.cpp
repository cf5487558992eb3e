// nav_drivers/SimLinkNodelet: the thin nodelet around SimLinkRos (hardware-in-the-loop).
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "sim_link_ros.h"

namespace nav_drivers {

class SimLinkNodelet : public nav_ros_util::WrapperNodelet<SimLinkRos> {};

}  // namespace nav_drivers

PLUGINLIB_EXPORT_CLASS(nav_drivers::SimLinkNodelet, nodelet::Nodelet)
