// Conversions between ROS messages and the planner core's plain types.
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <nav_msgs/Path.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <Eigen/Core>

#include <string>
#include <vector>

#include "nav_tangent/geometry.h"
#include "nav_tangent/path.h"

namespace nav_tangent {

/// x, y of a point (z dropped: the planner is 2-D).
Eigen::Vector2d toEigen(const geometry_msgs::Point& p);
geometry_msgs::Point toMsg(const Eigen::Vector2d& p);

/// Raw (not inflated) circles of an obstacle array, in the array's frame.
std::vector<Circle> toCircles(const nav_stack_msgs::CircleObstacleArray& msg);
nav_stack_msgs::CircleObstacleArray toMsg(const std::vector<Circle>& circles,
                                          const std::string& frame_id);

/// The path sampled at most spacing_m apart, each pose facing along the path (yaw of
/// the direction to the next point; the last keeps the previous one).
nav_msgs::Path toMsg(const Path& path, double spacing_m, const std::string& frame_id);

/// The points of a nav_msgs/Path (a route: waypoints in order).
std::vector<Eigen::Vector2d> toPoints(const nav_msgs::Path& msg);

}  // namespace nav_tangent
