// nav_tangent/ObstacleDetectorNodelet: obstacle detection in a nodelet manager.
#include <nav_ros_util/ros/wrapper_nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "obstacle_detector_ros.h"

namespace nav_tangent {

class ObstacleDetectorNodelet : public nav_ros_util::WrapperNodelet<ObstacleDetectorRos> {};

}  // namespace nav_tangent

PLUGINLIB_EXPORT_CLASS(nav_tangent::ObstacleDetectorNodelet, nodelet::Nodelet)
