// Round-trips every nav_stack_msgs message through ROS serialization (no master).
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cstdint>
#include <vector>

#include <nav_stack_msgs/CircleObstacleArray.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_stack_msgs/WheelSpeeds.h>

namespace {

template <typename M>
M roundTrip(const M& in) {
  const uint32_t size = ros::serialization::serializationLength(in);
  std::vector<uint8_t> buffer(size);
  ros::serialization::OStream out_stream(buffer.data(), size);
  ros::serialization::serialize(out_stream, in);
  EXPECT_EQ(out_stream.getLength(), 0u) << "serializer wrote fewer bytes than announced";
  M out;
  ros::serialization::IStream in_stream(buffer.data(), size);
  ros::serialization::deserialize(in_stream, out);
  return out;
}

TEST(Serialization, ReflectorScanRoundTrips) {
  nav_stack_msgs::ReflectorScan scan;
  scan.header.frame_id = "nav200_link";
  scan.header.stamp.sec = 12;
  scan.header.stamp.nsec = 500000000;
  scan.scan_time = 0.125f;
  scan.range = {1.5f, 2.25f, 7.0f};
  scan.bearing = {0.1f, 3.0f, 6.2f};
  scan.id = {3, -1, 7};

  const auto out = roundTrip(scan);
  EXPECT_EQ(out.header.frame_id, "nav200_link");
  EXPECT_EQ(out.header.stamp, scan.header.stamp);
  EXPECT_FLOAT_EQ(out.scan_time, 0.125f);
  ASSERT_EQ(out.range.size(), 3u);
  ASSERT_EQ(out.bearing.size(), 3u);
  ASSERT_EQ(out.id.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(out.range[i], scan.range[i]);
    EXPECT_FLOAT_EQ(out.bearing[i], scan.bearing[i]);
    EXPECT_EQ(out.id[i], scan.id[i]);
  }
}

TEST(Serialization, CircleObstacleArrayRoundTrips) {
  nav_stack_msgs::CircleObstacleArray array;
  array.header.frame_id = "map";
  nav_stack_msgs::CircleObstacle obstacle;
  obstacle.center.x = 2.10;
  obstacle.center.y = 3.45;
  obstacle.radius = 0.20;
  obstacle.id = 42;
  array.obstacles.push_back(obstacle);
  obstacle.center.x = 2.80;
  obstacle.center.y = 2.25;
  obstacle.id = 43;
  array.obstacles.push_back(obstacle);

  const auto out = roundTrip(array);
  EXPECT_EQ(out.header.frame_id, "map");
  ASSERT_EQ(out.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(out.obstacles[0].center.x, 2.10);
  EXPECT_DOUBLE_EQ(out.obstacles[0].center.y, 3.45);
  EXPECT_DOUBLE_EQ(out.obstacles[0].radius, 0.20);
  EXPECT_EQ(out.obstacles[0].id, 42u);
  EXPECT_DOUBLE_EQ(out.obstacles[1].center.x, 2.80);
  EXPECT_EQ(out.obstacles[1].id, 43u);
}

TEST(Serialization, WheelSpeedsRoundTrips) {
  nav_stack_msgs::WheelSpeeds cmd;
  cmd.header.frame_id = "base_link";
  cmd.left = -0.25;
  cmd.right = 0.5;
  const auto out = roundTrip(cmd);
  EXPECT_DOUBLE_EQ(out.left, -0.25);
  EXPECT_DOUBLE_EQ(out.right, 0.5);
}

}  // namespace
