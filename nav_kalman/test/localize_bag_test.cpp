// localize_bag on a bag this test writes (test/small_sim.h in the Fig. 9 room, 10 s, with
// a positioning-mode /nav200/pose 3 cm off in x): the shipped config is the default and
// states the defaults, a robot's nav200_pose_mode from --config or --param changes the
// poses, a --param overrides the files; errors are one line naming the key, exit 2 for
// the command line, 1 otherwise. No master.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "small_sim.h"

namespace {

using nav_kalman::testing::SmallSim;

const std::string kDir = ::testing::TempDir() + "localize_bag_test/";
const std::string kWorld = std::string(NAV_WORLD_DIR) + "/fig9.yaml";
constexpr double kPoseBiasM = 0.03;  ///< /nav200/pose is this far off in x

struct Replay {
  int status = -1;
  std::string out;                                ///< stdout
  std::vector<std::string> err;                   ///< stderr lines
  std::map<uint64_t, std::vector<double>> poses;  ///< stamp (ns) -> x, y, qz, qw of /pose
};

void writeBag(const std::string& path) {
  SmallSim sim;
  sim.reflectors = {{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {0.0, 5.0}}, {4, {2.5, 5.5}},
                    {5, {5.0, 4.5}}, {6, {5.0, 2.5}}, {7, {5.0, 0.5}}, {8, {2.0, 0.0}}};
  sim.mount = {0.0, 0.0, 0.0};  // as sensors.nav200 in fig9.yaml
  sim.pose = {2.0, 2.0, 0.0};
  sim.omega = 0.2;
  const double t0 = 100.0;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int k = 0; k < 80; ++k) {  // 10 s of scans
    std::vector<SmallSim::Tick> ticks;
    const auto scan = sim.scan(&ticks);
    for (const auto& tick : ticks) {
      sensor_msgs::JointState js;
      js.header.stamp = ros::Time(t0 + tick.wheels.t_s);
      js.name = {"left_wheel_joint", "right_wheel_joint"};
      js.position = {tick.wheels.left_rad, tick.wheels.right_rad};
      js.velocity = {tick.wheels.left_radps, tick.wheels.right_radps};
      bag.write("/joint_states", js.header.stamp, js);
    }
    nav_stack_msgs::ReflectorScan msg;
    msg.header.stamp = ros::Time(t0 + scan.stamp_s);
    msg.header.frame_id = "nav200_link";
    msg.scan_time = static_cast<float>(scan.scan_time_s);
    msg.range.assign(scan.range_m.begin(), scan.range_m.end());
    msg.bearing.assign(scan.bearing_rad.begin(), scan.bearing_rad.end());
    msg.id = scan.id;
    bag.write("/nav200/reflectors", ros::Time(t0 + sim.t), msg);
    // The NAV200's own pose at the end of the revolution (nav200_link = base_link here).
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = ros::Time(t0 + ticks.back().wheels.t_s);
    pose.header.frame_id = "map";
    pose.pose.pose.position.x = ticks.back().truth.x() + kPoseBiasM;
    pose.pose.pose.position.y = ticks.back().truth.y();
    pose.pose.pose.orientation.z = std::sin(ticks.back().truth.z() / 2);
    pose.pose.pose.orientation.w = std::cos(ticks.back().truth.z() / 2);
    pose.pose.covariance[0] = pose.pose.covariance[7] = 1e-4;  // 1 cm
    pose.pose.covariance[35] = 1e-4;
    bag.write("/nav200/pose", ros::Time(t0 + sim.t), pose);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class LocalizeBag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(std::system(("mkdir -p " + kDir).c_str()), 0);
    writeBag(kDir + "in.bag");
    std::ofstream(kDir + "empty.yaml") << "# no keys: every default\n";
    std::ofstream(kDir + "robot.yaml") << "nav200_pose_mode: always  # positioning mode\n";
    std::ofstream(kDir + "typo.yaml") << "gate_chi2: 13.8\ngate_chi: 13.8\n";
    std::ofstream(kDir + "broken.yaml") << "gate_chi2: [13.8\n";
  }

  /// localize_bag IN.bag OUT.bag `args` (with --world unless `world` is false).
  static Replay localizeBag(const std::string& args, bool world = true) {
    Replay r;
    const std::string out = kDir + "out.bag";
    std::remove(out.c_str());
    const std::string cmd = std::string(LOCALIZE_BAG) + " " + kDir + "in.bag " + out +
                            (world ? " --world " + kWorld : "") + " " + args + " >" + kDir +
                            "stdout.txt 2>" + kDir + "stderr.txt";
    const int status = std::system(cmd.c_str());
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(kDir + "stdout.txt");
    std::stringstream err(readFile(kDir + "stderr.txt"));
    for (std::string line; std::getline(err, line);) r.err.push_back(line);
    if (r.status != 0 || !std::ifstream(out)) return r;
    rosbag::Bag bag(out, rosbag::bagmode::Read);
    for (const auto& m : rosbag::View(bag, rosbag::TopicQuery("/pose"))) {
      const auto p = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>();
      const auto& q = p->pose.pose;
      r.poses[p->header.stamp.toNSec()] = {q.position.x, q.position.y, q.orientation.z,
                                           q.orientation.w};
    }
    return r;
  }

  /// The mean position difference a - b (x, y) over their common stamps after 2 s.
  static std::pair<double, double> meanShift(const Replay& a, const Replay& b) {
    double dx = 0.0, dy = 0.0;
    int n = 0;
    for (const auto& [stamp, p] : a.poses) {
      const auto q = b.poses.find(stamp);
      if (q == b.poses.end() || stamp < 102000000000u) continue;
      dx += p[0] - q->second[0];
      dy += p[1] - q->second[1];
      ++n;
    }
    EXPECT_GT(n, 500);
    return {dx / std::max(n, 1), dy / std::max(n, 1)};
  }

  /// One line on stderr holding `needle`, and the exit status.
  static void expectError(const std::string& args, int status, const std::string& needle,
                          bool world = true) {
    const Replay r = localizeBag(args, world);
    EXPECT_EQ(r.status, status) << args;
    ASSERT_EQ(r.err.size(), 1u) << args;
    EXPECT_NE(r.err[0].find(needle), std::string::npos) << r.err[0];
    EXPECT_EQ(r.err[0].rfind("localize_bag: ", 0), 0u) << r.err[0];
  }
};

TEST_F(LocalizeBag, TheShippedConfigIsTheDefaultAndStatesTheDefaults) {
  const Replay by_default = localizeBag("");
  ASSERT_EQ(by_default.status, 0) << by_default.err.at(0);
  EXPECT_GT(by_default.poses.size(), 900u);
  const Replay shipped = localizeBag(std::string("--config ") + NAV_KALMAN_CONFIG);
  ASSERT_EQ(shipped.status, 0);
  EXPECT_EQ(shipped.poses, by_default.poses);  // bit for bit
  const Replay empty = localizeBag("--config " + kDir + "empty.yaml");
  ASSERT_EQ(empty.status, 0);
  EXPECT_EQ(empty.poses, by_default.poses);
}

TEST_F(LocalizeBag, ARobotsPoseModeFromAFileOrAParam) {
  const Replay never = localizeBag("");
  const Replay by_param = localizeBag("--param nav200_pose_mode:=always");
  ASSERT_EQ(by_param.status, 0) << by_param.err.at(0);
  // The NAV200 poses also initialise the filter, at the first one, before the reflectors.
  ASSERT_FALSE(never.poses.empty());
  EXPECT_LT(by_param.poses.begin()->first, never.poses.begin()->first);
  // ... and pull the estimate towards their +x bias, which the reflectors hold back
  // (measured: 0.91 mm in x, 0.06 mm in y).
  const auto [dx, dy] = meanShift(by_param, never);
  EXPECT_GT(dx, 0.0005);
  EXPECT_LT(dx, kPoseBiasM);
  EXPECT_LT(std::abs(dy), 0.2 * dx);
  const Replay by_file = localizeBag(std::string("--config ") + NAV_KALMAN_CONFIG + " --config " +
                                     kDir + "robot.yaml");
  ASSERT_EQ(by_file.status, 0);
  EXPECT_EQ(by_file.poses, by_param.poses);
  // --param comes after every file; --world sets world_file like a --param.
  const Replay overridden =
      localizeBag(std::string("--config ") + NAV_KALMAN_CONFIG + " --config " + kDir +
                  "robot.yaml --param nav200_pose_mode:=never");
  ASSERT_EQ(overridden.status, 0);
  EXPECT_EQ(overridden.poses, never.poses);
  const Replay world_by_param = localizeBag("--param world_file:=" + kWorld, false);
  ASSERT_EQ(world_by_param.status, 0);
  EXPECT_EQ(world_by_param.poses, never.poses);
}

TEST_F(LocalizeBag, ValuesAreTypedAsTheNodeletTypesThem) {
  const Replay r = localizeBag("--param history_s:=3");  // an int for a double, as roscpp takes it
  EXPECT_EQ(r.status, 0);
  // `gate_chi2: 1e-6` is a string for roslaunch (YAML 1.1), so is it here.
  expectError("--param gate_chi2:=1e-6", 1,
              "KALMAN_BAG: KALMAN_PARAM: parameter gate_chi2 is not a number (from --param "
              "gate_chi2:=1e-6)");
  expectError("--param publish_tf:=maybe", 1, "parameter publish_tf is not a boolean");
}

TEST_F(LocalizeBag, ConfigErrorsNameTheKeyAndExit1) {
  expectError("--param nav200_pose_mode:=sometimes", 1,
              "parameter nav200_pose_mode = 'sometimes' is not one of the allowed values (from "
              "--param nav200_pose_mode:=sometimes)");
  expectError("--param gate_chi2:=0.01", 1, "parameter gate_chi2 = 0.01 is outside [0.1, 1000]");
  expectError("--param gate_chi:=13.8", 1, "parameter gate_chi is not a parameter of this node");
  expectError("--config " + kDir + "typo.yaml", 1,
              "parameter gate_chi is not a parameter of this node (from " + kDir + "typo.yaml)");
  expectError("--config /nonexistent/robot.yaml", 1,
              "PARAM_FILE: /nonexistent/robot.yaml cannot be read");
  expectError("--config " + kDir + "broken.yaml", 1, "broken.yaml is not valid YAML: line ");
  expectError("--world /nonexistent/world.yaml", 1, "/nonexistent/world.yaml");
}

TEST_F(LocalizeBag, CommandLineErrorsExit2) {
  expectError("--param gate_chi2", 2, "--param 'gate_chi2' is not NAME:=VALUE");
  expectError("--param :=3", 2, "'' is not a parameter name");
  expectError("--param map_frame:=", 2, "parameter map_frame has no value");
  expectError("--config", 2, "unexpected argument '--config'");
  expectError("--frobnicate", 2, "unexpected argument '--frobnicate'");
  expectError("", 2, "no world file: --world W.yaml", false);
}

TEST_F(LocalizeBag, HelpNamesTheDefaultConfig) {
  const Replay r = localizeBag("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: localize_bag IN.bag OUT.bag --world W.yaml"), std::string::npos);
  EXPECT_NE(r.out.find("config/localizer.yaml"), std::string::npos);
}

}  // namespace
