// nav_tangent/PlannerNodelet: the Tangent planner in a nodelet manager.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "planner_ros.h"

namespace nav_tangent {

class PlannerNodelet : public nav_ros_util::WrapperNodelet<PlannerRos> {};

}  // namespace nav_tangent

PLUGINLIB_EXPORT_CLASS(nav_tangent::PlannerNodelet, nodelet::Nodelet)
