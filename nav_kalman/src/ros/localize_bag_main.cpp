// rosrun nav_kalman localize_bag IN.bag OUT.bag --world W.yaml
//
// Runs the localizer (the nodelet's own pipeline) over a recorded bag as fast as it can:
// /joint_states, /nav200/reflectors, /nav200/pose and /initialpose in bag order; writes
// /pose and /pose_predicted to OUT.bag, stamped as the live node stamps them (header stamp
// = the odometry stamp; bag time = header stamp). No ROS master needed. Two runs on the
// same input write the same poses, bit for bit. Errors: one line on stderr, exit 1.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <iostream>
#include <string>

#include "pipeline.h"

int main(int argc, char** argv) {
  std::string in, out, world;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--world" && i + 1 < argc) {
      world = argv[++i];
    } else if (!arg.empty() && arg[0] != '-' && in.empty()) {
      in = arg;
    } else if (!arg.empty() && arg[0] != '-' && out.empty()) {
      out = arg;
    } else {
      std::cerr << "localize_bag: unexpected argument '" << arg
                << "' (usage: localize_bag IN.bag OUT.bag --world W.yaml)" << std::endl;
      return 2;
    }
  }
  if (in.empty() || out.empty() || world.empty()) {
    std::cerr << "localize_bag: usage: localize_bag IN.bag OUT.bag --world W.yaml" << std::endl;
    return 2;
  }
  try {
    ros::Time::init();
    nav_kalman::LocalizerPipeline pipeline(nav_kalman::optionsFromWorld(world));
    rosbag::Bag input(in, rosbag::bagmode::Read);
    rosbag::Bag output(out, rosbag::bagmode::Write);
    const std::vector<std::string> topics{"/joint_states", "/nav200/reflectors", "/nav200/pose",
                                          "/initialpose"};
    rosbag::View view(input, rosbag::TopicQuery(topics));
    long poses = 0;
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == "/joint_states") {
        const auto msg = m.instantiate<sensor_msgs::JointState>();
        if (!msg) continue;
        if (const auto est = pipeline.onJointState(*msg)) {
          output.write("/pose", est->pose.header.stamp, est->pose);
          output.write("/pose_predicted", est->pose.header.stamp, est->predicted);
          ++poses;
        }
      } else if (m.getTopic() == "/nav200/reflectors") {
        if (const auto msg = m.instantiate<nav_stack_msgs::ReflectorScan>()) pipeline.onScan(*msg);
      } else if (m.getTopic() == "/nav200/pose") {
        if (const auto msg = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>())
          pipeline.onNav200Pose(*msg);
      } else if (m.getTopic() == "/initialpose") {
        if (const auto msg = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>())
          pipeline.onInitialPose(*msg);
      }
    }
    output.close();
    const auto& s = pipeline.localizer().stats();
    std::cerr << "localize_bag: " << poses << " poses written; " << s.scans << " scans, "
              << s.accepted << "/" << s.observations << " reflector observations accepted, "
              << s.recoveries << " recoveries" << std::endl;
    return poses > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "localize_bag: KALMAN_BAG: " << e.what() << std::endl;
    return 1;
  }
}
