// nav_hil/SimLinkNodelet: the thin nodelet around SimLinkRos (hardware-in-the-loop).
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "sim_link_ros.h"

namespace nav_hil {

class SimLinkNodelet : public nav_ros_util::WrapperNodelet<SimLinkRos> {};

}  // namespace nav_hil

PLUGINLIB_EXPORT_CLASS(nav_hil::SimLinkNodelet, nodelet::Nodelet)
