#include "conversions.h"

#include <nav_ros_util/ros/yaw.h>
#include <cmath>

namespace nav_tangent {

Eigen::Vector2d toEigen(const geometry_msgs::Point& p) { return {p.x, p.y}; }

geometry_msgs::Point toMsg(const Eigen::Vector2d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = 0.0;
  return m;
}

std::vector<Circle> toCircles(const nav_stack_msgs::CircleObstacleArray& msg) {
  std::vector<Circle> out;
  out.reserve(msg.obstacles.size());
  for (const auto& o : msg.obstacles) out.push_back(Circle{toEigen(o.center), o.radius});
  return out;
}

nav_stack_msgs::CircleObstacleArray toMsg(const std::vector<Circle>& circles,
                                          const std::string& frame_id) {
  nav_stack_msgs::CircleObstacleArray msg;
  msg.header.frame_id = frame_id;
  for (size_t i = 0; i < circles.size(); ++i) {
    nav_stack_msgs::CircleObstacle o;
    o.center = toMsg(circles[i].center);
    o.radius = circles[i].radius;
    o.id = static_cast<uint32_t>(i);
    msg.obstacles.push_back(o);
  }
  return msg;
}

nav_msgs::Path toMsg(const Path& path, double spacing_m, const std::string& frame_id) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame_id;
  const auto points = path.sample(spacing_m);
  msg.poses.resize(points.size());
  double yaw = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i + 1 < points.size()) {
      const Eigen::Vector2d d = points[i + 1] - points[i];
      if (d.squaredNorm() > 0.0) yaw = std::atan2(d.y(), d.x());
    }
    auto& pose = msg.poses[i];
    pose.header.frame_id = frame_id;
    pose.pose.position = toMsg(points[i]);
    pose.pose.orientation = nav_ros_util::yawToQuaternion(yaw);
  }
  return msg;
}

std::vector<Eigen::Vector2d> toPoints(const nav_msgs::Path& msg) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(msg.poses.size());
  for (const auto& p : msg.poses) out.push_back(toEigen(p.pose.position));
  return out;
}

}  // namespace nav_tangent
