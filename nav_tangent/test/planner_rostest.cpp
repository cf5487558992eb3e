// Black-box test of nav_tangent/PlannerNodelet through its topics.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <functional>
#include <mutex>

namespace {

class PlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    plan_sub_ = nh_.subscribe("plan", 10, &PlannerTest::onPlan, this);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 1, true);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1);
    obstacle_pub_ = nh_.advertise<nav_stack_msgs::CircleObstacleArray>("obstacles", 1, true);
    spinner_.start();
    ASSERT_TRUE(waitFor([&] { return goal_pub_.getNumSubscribers() > 0; }, 20.0))
        << "the planner never subscribed to the goal topic";
  }

  void onPlan(const nav_msgs::Path& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_plan_ = msg;
    ++plans_;
  }

  static bool waitFor(const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end) {
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  int plans() {
    std::lock_guard<std::mutex> lock(mutex_);
    return plans_;
  }

  nav_msgs::Path plan() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_plan_;
  }

  /// Sends something and waits for the next plan it causes.
  nav_msgs::Path nextPlan(const std::function<void()>& send) {
    const int before = plans();
    send();
    EXPECT_TRUE(waitFor([&] { return plans() > before; }, 10.0)) << "no new plan";
    return plan();
  }

  void sendPose(double x, double y) { sendPose(x, y, ros::Time::now()); }

  void sendGoal(double x, double y, const std::string& frame = "map") {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = frame;
    g.header.stamp = ros::Time(0);
    g.pose.position.x = x;
    g.pose.position.y = y;
    g.pose.orientation.w = 1.0;
    goal_pub_.publish(g);
  }

  /// obstacle detection's report: the list (here empty) and the newest reading's stamp.
  void sendReport(const ros::Time& stamp) {
    nav_stack_msgs::CircleObstacleArray a;
    a.header.frame_id = "map";
    a.header.stamp = stamp;
    obstacle_pub_.publish(a);
  }

  void sendPose(double x, double y, const ros::Time& stamp) {
    geometry_msgs::PoseWithCovarianceStamped p;
    p.header.frame_id = "map";
    p.header.stamp = stamp;
    p.pose.pose.position.x = x;
    p.pose.pose.position.y = y;
    p.pose.pose.orientation.w = 1.0;
    pose_pub_.publish(p);
  }

  void sendObstacle(double x, double y, double r) {
    nav_stack_msgs::CircleObstacleArray a;
    a.header.frame_id = "map";
    a.header.stamp = ros::Time::now();
    nav_stack_msgs::CircleObstacle o;
    o.center.x = x;
    o.center.y = y;
    o.radius = r;
    o.id = 1;
    a.obstacles.push_back(o);
    obstacle_pub_.publish(a);
  }

  static void expectPath(const nav_msgs::Path& path, double x0, double y0, double x1, double y1) {
    ASSERT_GE(path.poses.size(), 2u);
    EXPECT_EQ(path.header.frame_id, "map");
    EXPECT_NEAR(path.poses.front().pose.position.x, x0, 1e-6);
    EXPECT_NEAR(path.poses.front().pose.position.y, y0, 1e-6);
    EXPECT_NEAR(path.poses.back().pose.position.x, x1, 1e-6);
    EXPECT_NEAR(path.poses.back().pose.position.y, y1, 1e-6);
    for (size_t i = 1; i < path.poses.size(); ++i) {
      const auto& a = path.poses[i - 1].pose.position;
      const auto& b = path.poses[i].pose.position;
      ASSERT_LE(std::hypot(b.x - a.x, b.y - a.y), 0.02 + 1e-9);
    }
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber plan_sub_;
  ros::Publisher pose_pub_, goal_pub_, obstacle_pub_;
  std::mutex mutex_;
  nav_msgs::Path last_plan_;
  int plans_ = 0;
};

TEST_F(PlannerTest, GoalInPathOutThenReplannedAroundANewObstacle) {
  sendPose(0.5, 0.5);
  ros::WallDuration(0.3).sleep();
  // (1) Goal in, straight path out.
  auto path = nextPlan([&] { sendGoal(4.0, 0.5); });
  expectPath(path, 0.5, 0.5, 4.0, 0.5);
  EXPECT_LE(path.poses.size(), 177u);  // 3.5 m at <= 2 cm: a straight line

  // (2) An obstacle on the line: a new path that clears it by r_B + r_R + margin.
  path = nextPlan([&] { sendObstacle(2.25, 0.55, 0.20); });
  expectPath(path, 0.5, 0.5, 4.0, 0.5);
  double clearance = 1e9;
  for (const auto& p : path.poses) {
    clearance = std::min(clearance, std::hypot(p.pose.position.x - 2.25, p.pose.position.y - 0.55));
  }
  EXPECT_GE(clearance, 0.20 + 0.30 + 0.03 - 1e-6);
  EXPECT_LE(clearance, 0.20 + 0.30 + 0.03 + 1e-3);  // and hugs it: shortest

  // (3) A goal inside the collision circle: empty plan (the robot stops).
  path = nextPlan([&] { sendGoal(2.25, 0.7); });
  EXPECT_TRUE(path.poses.empty());

  // (4) A goal in another frame goes through tf.
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "map";
  t.child_frame_id = "shifted";
  t.transform.translation.x = 1.0;
  t.transform.rotation.w = 1.0;
  broadcaster.sendTransform(t);
  ros::WallDuration(0.5).sleep();
  path = nextPlan([&] { sendGoal(3.0, 0.0, "shifted"); });  // (4.0, 0.0) in map
  expectPath(path, 0.5, 0.5, 4.0, 0.0);
}

// planner_detection.test: obstacles_max_age_s 1.0.
TEST_F(PlannerTest, DetectionBlindWithholdsThePlan) {
  const ros::Time t0 = ros::Time::now();
  sendPose(0.5, 0.5, t0);
  ros::WallDuration(0.3).sleep();
  // (1) Detection has not reported (its start-up list is stamped zero): no plan yet.
  sendReport(ros::Time());
  ros::WallDuration(0.3).sleep();
  auto path = nextPlan([&] { sendGoal(4.0, 0.5); });
  EXPECT_TRUE(path.poses.empty()) << "a plan while obstacle detection has not looked";
  // (2) Its first report releases the plan.
  path = nextPlan([&] { sendReport(t0); });
  expectPath(path, 0.5, 0.5, 4.0, 0.5);
  // (3) The robot moves on (its pose 1.5 s later), detection silent: the plan is withdrawn.
  path = nextPlan([&] { sendPose(1.0, 0.5, t0 + ros::Duration(1.5)); });
  EXPECT_TRUE(path.poses.empty()) << "the plan kept while detection is blind";
  // (4) Reports again (still within the age: no new plan on a second pose) ...
  path = nextPlan([&] { sendReport(t0 + ros::Duration(1.4)); });
  expectPath(path, 1.0, 0.5, 4.0, 0.5);  // from where the robot is now
  const int before = plans();
  sendPose(1.1, 0.5, t0 + ros::Duration(2.3));
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(plans(), before) << "a pose within the age changed the plan";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_rostest");
  return RUN_ALL_TESTS();
}
