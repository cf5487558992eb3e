// Black-box test of nav_kalman/LocalizerNodelet through its topics: a small simulated run
// (test/small_sim.h, the Fig. 9 room's reflectors) goes in as /joint_states, /odom and
// /nav200/reflectors; /pose must track the truth and map->odom must close the loop.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <map>
#include <mutex>

#include "small_sim.h"

namespace {

using nav_kalman::testing::SmallSim;

class LocalizerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    pose_sub_ = nh_.subscribe("pose", 1000, &LocalizerTest::onPose, this);
    tf_sub_ = nh_.subscribe("tf", 1000, &LocalizerTest::onTf, this);
    js_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 1000);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 1000);
    scan_pub_ = nh_.advertise<nav_stack_msgs::ReflectorScan>("nav200/reflectors", 100);
    spinner_.start();
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30.0);
    while ((js_pub_.getNumSubscribers() == 0 || scan_pub_.getNumSubscribers() == 0 ||
            odom_pub_.getNumSubscribers() == 0) &&
           ros::WallTime::now() < end) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(js_pub_.getNumSubscribers(), 0u);
  }
  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    poses_[msg.header.stamp] = msg;
  }
  void onTf(const tf2_msgs::TFMessage& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : msg.transforms) {
      if (t.header.frame_id == "map" && t.child_frame_id == "odom") ++map_odom_;
    }
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber pose_sub_, tf_sub_;
  ros::Publisher js_pub_, odom_pub_, scan_pub_;
  std::mutex mutex_;
  std::map<ros::Time, geometry_msgs::PoseWithCovarianceStamped> poses_;
  int map_odom_ = 0;
};

TEST_F(LocalizerTest, TracksASimulatedRunAndPublishesMapToOdom) {
  SmallSim sim;
  sim.reflectors = {{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {0.0, 5.0}}, {4, {2.5, 5.5}},
                    {5, {5.0, 4.5}}, {6, {5.0, 2.5}}, {7, {5.0, 0.5}}, {8, {2.0, 0.0}}};
  sim.mount = {0.0, 0.0, 0.0};  // as sensors.nav200 in fig9.yaml
  sim.pose = {2.0, 2.0, 0.0};
  sim.omega = 0.2;
  const double t0 = 100.0;  // stamps from 100 s on
  std::map<ros::Time, Eigen::Vector3d> truth;
  Eigen::Vector3d odom(0, 0, 0);  // odom->base_link: dead reckoning from the wheels
  double last_l = 0, last_r = 0;
  for (int k = 0; k < 80; ++k) {  // 10 s of scans
    std::vector<SmallSim::Tick> ticks;
    auto scan = sim.scan(&ticks);
    for (const auto& tick : ticks) {
      const ros::Time stamp(t0 + tick.wheels.t_s);
      sensor_msgs::JointState js;
      js.header.stamp = stamp;
      js.name = {"left_wheel_joint", "right_wheel_joint"};
      js.position = {tick.wheels.left_rad, tick.wheels.right_rad};
      js.velocity = {tick.wheels.left_radps, tick.wheels.right_radps};
      js_pub_.publish(js);
      const double dl = sim.wheel_radius * (tick.wheels.left_rad - last_l);
      const double dr = sim.wheel_radius * (tick.wheels.right_rad - last_r);
      last_l = tick.wheels.left_rad;
      last_r = tick.wheels.right_rad;
      const double ds = 0.5 * (dl + dr), dth = (dr - dl) / sim.wheel_base;
      odom += Eigen::Vector3d(ds * std::cos(odom.z() + dth / 2), ds * std::sin(odom.z() + dth / 2),
                              dth);
      nav_msgs::Odometry o;
      o.header.stamp = stamp;
      o.header.frame_id = "odom";
      o.child_frame_id = "base_link";
      o.pose.pose.position.x = odom.x();
      o.pose.pose.position.y = odom.y();
      o.pose.pose.orientation.z = std::sin(odom.z() / 2);
      o.pose.pose.orientation.w = std::cos(odom.z() / 2);
      odom_pub_.publish(o);
      truth[stamp] = tick.truth;
      ros::WallDuration(0.001).sleep();
    }
    nav_stack_msgs::ReflectorScan msg;
    msg.header.stamp = ros::Time(t0 + scan.stamp_s);
    msg.header.frame_id = "nav200_link";
    msg.scan_time = static_cast<float>(scan.scan_time_s);
    msg.range.assign(scan.range_m.begin(), scan.range_m.end());
    msg.bearing.assign(scan.bearing_rad.begin(), scan.bearing_rad.end());
    msg.id = scan.id;
    scan_pub_.publish(msg);
  }
  ros::WallDuration(1.0).sleep();
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_GT(poses_.size(), 500u);
  double max_err = 0.0;
  int compared = 0;
  for (const auto& [stamp, pose] : poses_) {
    if (stamp.toSec() < t0 + 2.0 || !truth.count(stamp)) continue;
    const auto& t = truth[stamp];
    max_err = std::max(
        max_err, std::hypot(pose.pose.pose.position.x - t.x(), pose.pose.pose.position.y - t.y()));
    EXPECT_EQ(pose.header.frame_id, "map");
    ++compared;
  }
  EXPECT_GT(compared, 500);
  EXPECT_LT(max_err, 0.02) << "max position error after 2 s";
  EXPECT_GT(map_odom_, 100);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_rostest");
  return RUN_ALL_TESTS();
}
