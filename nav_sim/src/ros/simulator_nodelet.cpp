// nav_sim/SimulatorNodelet: the simulated robot in a nodelet manager.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "simulator_ros.h"

namespace nav_sim {

class SimulatorNodelet : public nav_ros_util::WrapperNodelet<SimulatorRos> {};

}  // namespace nav_sim

PLUGINLIB_EXPORT_CLASS(nav_sim::SimulatorNodelet, nodelet::Nodelet)
