// nav_drivers/LcmBridgeNodelet: the thin nodelet around LcmBridgeRos.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "lcm_bridge_ros.h"

namespace nav_drivers {

class LcmBridgeNodelet : public nav_ros_util::WrapperNodelet<LcmBridgeRos> {};

}  // namespace nav_drivers

PLUGINLIB_EXPORT_CLASS(nav_drivers::LcmBridgeNodelet, nodelet::Nodelet)
