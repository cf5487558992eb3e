// The ROS side of the simulator: drives /clock (sim time) from its own thread, publishes
// the robot's sensors and ground truth, takes /wheel_cmd or /cmd_vel. No physics here.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <nav_world/common.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "nav_sim/simulator.h"
#include "nav_sim/wheel_history.h"

namespace nav_sim {

class SimulatorRos {
 public:
  SimulatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~SimulatorRos();

 private:
  void run();
  void publishOutputs();
  void publishWorldMarkers(const nav_world::World& world);
  void onWheelCmd(const nav_stack_msgs::WheelSpeeds& msg);
  void onCmdVel(const geometry_msgs::Twist& msg);
  void onObstacles(const nav_stack_msgs::CircleObstacleArray& msg);
  void onDisturb(const std_msgs::String& msg);

  ros::NodeHandle nh_;
  std::unique_ptr<Simulator> sim_;
  double real_time_factor_ = 1.0;  ///< 0: as fast as the stack keeps up
  /// wall_clock: no /clock; every stamp is the wall time of its sim time (epoch_ + t, the
  /// epoch the wall time the clock started at, latched on sim/epoch), for a stack on the
  /// wall clock as on the robot (nav_hil/robot_emulated.launch). Real time only.
  bool wall_clock_ = false;
  double epoch_s_ = 0.0;
  ros::Time stampAt(double t_s) const { return ros::Time(epoch_s_ + t_s); }
  double clock_step_s_ = 0.01;
  double clock_publish_period_s_ = 0.01;  ///< /clock at most this often (sim time)
  double command_timeout_s_ = 0.5;
  bool obstacle_oracle_ = false;
  bool publish_odom_tf_ = true;  ///< false in hardware-in-the-loop runs (the bridge's)
  double sync_period_s_ = 0.02;  ///< wait for a command each period (0: never)
  double sync_timeout_wall_s_ = 0.2;
  double start_timeout_wall_s_ = 30.0;  ///< wait this long for the stack before the clock
  double idle_real_time_factor_ = 5.0;  ///< lock-step mode before a controller engages
  /// subscribers of /sonar (the obstacle detector, which listens to /scan and /sonar
  /// together) to wait for: a detector that joins late misses the first obstacles.
  int start_detector_subscribers_ = 0;
  /// > 0: the lock-step also waits for obstacle detection's report to be at most this far
  /// behind the clock (s of sim time)
  double detector_lag_s_ = 0.0;
  /// subscribers of /joint_states and the NAV200 to wait for (a recorder too)
  int start_subscribers_ = 1;
  /// subscribers of /joint_states to wait for (start_subscribers, and robot_state_publisher
  /// when it publishes the wheel frames)
  int start_joint_state_subscribers_ = 1;
  /// subscribers of /ground_truth to wait for (a scenario or soak monitor, which measures
  /// from its first message: one that joins late misses the start)
  int start_truth_subscribers_ = 0;
  std::string odom_frame_ = nav_world::frames::kOdom, base_frame_ = nav_world::frames::kBaseLink,
              map_frame_ = nav_world::frames::kMap;
  ros::Publisher epoch_pub_;
  ros::Publisher clock_pub_, joint_pub_, odom_pub_, truth_pub_, scan_pub_, nav200_scan_pub_,
      nav200_pose_pub_, sonar_pub_, obstacles_pub_, world_pub_;
  std::vector<ros::Subscriber> subs_;
  tf2_ros::TransformBroadcaster tf_;

  // Guarded by mutex_: the command from the subscriber threads to the sim thread.
  std::mutex mutex_;
  double cmd_left_ = 0.0, cmd_right_ = 0.0, cmd_t_ = -1e9;
  double last_cmd_stamp_ = -1e9;
  /// Hardware in the loop at a real-time factor: the emulated motors' true speeds by the
  /// wall time they were measured at (sim/wheel_truth's stamps), oldest first. Each step
  /// runs the speeds at the middle of its own wall time (wall start + sim time / factor,
  /// between the samples around it: nav_sim/wheel_history.h), so a
  /// clock that stalled and catches up replays the speeds the motors had meanwhile rather
  /// than holding the newest over the whole gap (the robot's truth would part from its
  /// encoders by the distance driven during the stall: 5 cm measured on a busy machine).
  bool wheels_by_wall_time_ = false;
  WheelHistory wheel_history_;
  double last_obstacles_stamp_ = 0.0;  ///< newest /obstacles stamp (0: none yet)
  std::vector<nav_world::Disturbance> pending_disturbances_;  ///< from ~disturb, t relative
  std::condition_variable command_arrived_;                   ///< wakes the lock-step wait
  std::atomic<double> sim_time_{0.0};                         ///< for the subscriber threads
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace nav_sim
