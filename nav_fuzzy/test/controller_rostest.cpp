// Black-box test of nav_fuzzy/ControllerNodelet through its topics.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <ros/ros.h>

#include <cmath>
#include <functional>
#include <mutex>

namespace {

class ControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    wheel_sub_ = nh_.subscribe("wheel_cmd", 100, &ControllerTest::onWheels, this);
    twist_sub_ = nh_.subscribe("cmd_vel", 100, &ControllerTest::onTwist, this);
    plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
    spinner_.start();
    // The nodelet compiles its table first, then subscribes.
    ASSERT_TRUE(waitFor(
        [&] {
          return pose_pub_.getNumSubscribers() > 0 && plan_pub_.getNumSubscribers() > 0 &&
                 wheel_sub_.getNumPublishers() > 0 && twist_sub_.getNumPublishers() > 0;
        },
        30.0))
        << "the controller never connected (/pose, /plan, /wheel_cmd, /cmd_vel)";
  }

  void onWheels(const nav_stack_msgs::WheelSpeeds& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = msg;
    ++count_;
  }
  void onTwist(const geometry_msgs::Twist& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    twist_ = msg;
  }
  int count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  nav_stack_msgs::WheelSpeeds last() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  geometry_msgs::Twist twist() {
    std::lock_guard<std::mutex> lock(mutex_);
    return twist_;
  }
  static bool waitFor(const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end) {
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }
  void sendPose(double x, double y, double yaw, const std::string& frame = "map") {
    geometry_msgs::PoseWithCovarianceStamped p;
    p.header.frame_id = frame;
    p.header.stamp = ros::Time::now();
    p.pose.pose.position.x = x;
    p.pose.pose.position.y = y;
    p.pose.pose.orientation.z = std::sin(yaw / 2);
    p.pose.pose.orientation.w = std::cos(yaw / 2);
    pose_pub_.publish(p);
  }
  void sendStraightPlan(double length) {
    nav_msgs::Path path;
    path.header.frame_id = "map";
    path.header.stamp = ros::Time::now();
    for (double s = 0; s <= length + 1e-9; s += 0.02) {
      geometry_msgs::PoseStamped p;
      p.pose.position.x = s;
      p.pose.orientation.w = 1.0;
      path.poses.push_back(p);
    }
    plan_pub_.publish(path);
  }
  /// Publishes the pose at 50 Hz for `seconds`.
  void holdPose(double x, double y, double yaw, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end) {
      sendPose(x, y, yaw);
      ros::WallDuration(0.02).sleep();
    }
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber wheel_sub_, twist_sub_;
  ros::Publisher plan_pub_, pose_pub_;
  std::mutex mutex_;
  nav_stack_msgs::WheelSpeeds last_;
  geometry_msgs::Twist twist_;
  int count_ = 0;
};

TEST_F(ControllerTest, DrivesAlongThePlanAndStopsWhenThePoseGoesStale) {
  // Poses but no plan yet: a zero command for each pose (trigger "pose").
  holdPose(0.0, 0.0, 0.0, 0.5);
  EXPECT_GT(count(), 5) << "no /wheel_cmd from the controller";
  EXPECT_EQ(last().left, 0.0);
  EXPECT_EQ(last().right, 0.0);

  // A straight plan ahead and a pose on it: both wheels forward, equal, within limits.
  sendStraightPlan(3.0);
  holdPose(0.0, 0.0, 0.0, 1.0);
  auto w = last();
  EXPECT_GT(w.left, 0.1);
  EXPECT_NEAR(w.left, w.right, 1e-6);
  EXPECT_LE(w.left, 0.5 + 1e-9);
  EXPECT_EQ(w.header.frame_id, "base_link");
  EXPECT_NEAR(twist().linear.x, 0.5 * (w.left + w.right), 1e-3);

  // The path to the left of the robot (robot 5 cm right of it, paper: theta_E < 0, turn
  // left): the right wheel runs faster.
  holdPose(0.5, -0.05, 0.0, 0.5);
  w = last();
  EXPECT_GT(w.right, w.left);
  EXPECT_GT(twist().angular.z, 0.0);

  // Poses in the wrong frame are ignored: the last good one goes stale and it stops.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(1.0);
  while (ros::WallTime::now() < end) {
    sendPose(0.6, 0.0, 0.0, "odom");
    ros::WallDuration(0.02).sleep();
  }
  w = last();
  EXPECT_EQ(w.left, 0.0);
  EXPECT_EQ(w.right, 0.0);

  // An empty plan stops it too, even with fresh poses.
  holdPose(0.6, 0.0, 0.0, 0.3);
  EXPECT_GT(last().left, 0.0);
  plan_pub_.publish(nav_msgs::Path());
  holdPose(0.6, 0.0, 0.0, 0.3);
  EXPECT_EQ(last().left, 0.0);
  EXPECT_EQ(last().right, 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "controller_rostest");
  return RUN_ALL_TESTS();
}
