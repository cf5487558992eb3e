// rosrun nav_kalman survey_reflectors RUN.bag --world W.yaml --out W_surveyed.yaml
//                                     --anchors ID,ID[,ID] [--start X,Y,YAW] [--report PREFIX]
//
// The reflector survey (nav_kalman/survey.h) on a recorded drive: /joint_states (the wheel
// joints of config/localizer.yaml) and /nav200/reflectors (landmark mode: range and bearing
// of every reflector the head passed; the labels are not used), and the first
// /initialpose for the start, unless --start gives it, else the world's start. The world
// gives the robot, the NAV200's mounting and noise and the starting map (rough, partial:
// the anchors must be exact). Writes the world with the surveyed reflectors (W_surveyed.yaml;
// each with its sigma in a comment), PREFIX.json and, where the workstation side is
// installed, PREFIX.png (nav_sim's render_survey; default PREFIX: beside --out,
// W_surveyed_report). No ROS master needed. Exit 0 done, 1 an error, 2 a wrong command line.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_world/world.h>
#include <ros/package.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "conversions.h"
#include "nav_kalman/survey.h"
#include "nav_kalman/survey_report.h"
#include "nav_kalman/world_options.h"

namespace {

/// Wheel data that begins this much (s) after the first reflector scan did not begin at
/// the world's start (the simulator and a robot publish both from their first instant).
constexpr double kWheelsLateS = 0.5;

constexpr char kUsage[] =
    "usage: survey_reflectors RUN.bag --world W.yaml --out W_surveyed.yaml --anchors ID,ID[,ID]\n"
    "                         [--start X,Y,YAW] [--report PREFIX] [--left-joint NAME]\n"
    "                         [--right-joint NAME]\n"
    "  --anchors  two or three reflectors of the world whose positions you measured: they\n"
    "             stay as given and fix the map frame (the drive's ranges and bearings only\n"
    "             place the reflectors relative to each other)\n"
    "  --start    the robot's pose at the drive's start (m, m, rad in map, within ~0.3 m and\n"
    "             ~5 deg); default: the bag's first /initialpose, else the world's start";

struct UsageError {
  std::string what;
};

std::vector<double> numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    try {
      size_t used = 0;
      out.push_back(std::stod(tok, &used));
      if (used != tok.size() || !std::isfinite(out.back())) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw UsageError{what + ": '" + tok + "' is not a number"};
    }
  }
  return out;
}

/// The PNG report, drawn by the workstation side (nav_sim's render_survey: the robot side
/// has no OpenCV). Returns the PNG's path, or "" when nav_sim is not installed (a note
/// says how to draw it elsewhere); throws when the renderer fails.
std::string renderPng(const std::string& json, const std::string& png, const std::string& title) {
  if (ros::package::getPath("nav_sim").empty()) {
    std::fprintf(stderr,
                 "survey_reflectors: no PNG report here (the robot side has no OpenCV): on a "
                 "workstation, rosrun nav_sim render_survey %s %s\n",
                 json.c_str(), png.c_str());
    return "";
  }
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start render_survey");
  if (pid == 0) {
    execlp("rosrun", "rosrun", "nav_sim", "render_survey", json.c_str(), png.c_str(), "--title",
           title.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("rosrun nav_sim render_survey " + json + " " + png + " failed (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  return png;
}

void progress(double done, double total) {
  std::fprintf(stderr, "survey_reflectors: %.0f of %.0f s of the drive solved\n", done, total);
}

}  // namespace

int main(int argc, char** argv) {
  std::string bag_path, world_path, out_path, report, left = "left_wheel_joint",
                                                      right = "right_wheel_joint";
  std::set<int> anchors;
  std::optional<Eigen::Vector3d> start;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw UsageError{a + " needs a value"};
        return argv[++i];
      };
      if (a == "--world")
        world_path = next();
      else if (a == "--out")
        out_path = next();
      else if (a == "--report")
        report = next();
      else if (a == "--left-joint")
        left = next();
      else if (a == "--right-joint")
        right = next();
      else if (a == "--anchors") {
        for (double v : numbers(next(), "--anchors")) {
          if (v != std::floor(v)) throw UsageError{"--anchors: ids are whole numbers"};
          anchors.insert(static_cast<int>(v));
        }
      } else if (a == "--start") {
        const auto v = numbers(next(), "--start");
        if (v.size() != 3) throw UsageError{"--start is X,Y,YAW"};
        start = Eigen::Vector3d(v[0], v[1], v[2]);
      } else if (a == "-h" || a == "--help") {
        std::cout << kUsage << "\n";
        return 0;
      } else if (!a.empty() && a[0] != '-' && bag_path.empty())
        bag_path = a;
      else
        throw UsageError{"unknown argument '" + a + "'"};
    }
    if (bag_path.empty() || world_path.empty() || out_path.empty())
      throw UsageError{"RUN.bag, --world and --out are required"};
    if (anchors.size() < 2 || anchors.size() > 3)
      throw UsageError{"--anchors: give two or three reflector ids"};
  } catch (const UsageError& e) {
    std::cerr << "survey_reflectors: " << e.what << "\n" << kUsage << "\n";
    return 2;
  }
  if (report.empty()) {
    report = out_path;
    const size_t dot = report.rfind(".yaml");
    if (dot != std::string::npos && dot + 5 == report.size()) report.resize(dot);
    report += "_report";
  }

  try {
    using namespace nav_world;
    const World world = loadWorld(
        world_path,
        kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
        kStart | kGoal | kObstacles | kDisturbances);
    std::string world_text;
    {
      std::ifstream f(world_path);
      std::stringstream ss;
      ss << f.rdbuf();
      world_text = ss.str();
    }
    const nav_kalman::LocalizerOptions lo = nav_kalman::fromWorld(world);
    nav_kalman::SurveyInput in;
    for (const auto& r : world.reflectors) in.start_map[r.id] = r.position_m;
    in.anchors = anchors;
    for (int id : anchors)
      if (!in.start_map.count(id))
        throw std::invalid_argument("SURVEY_ANCHORS: anchor " + std::to_string(id) + " is not in " +
                                    world_path + "'s reflectors");
    std::optional<std::pair<double, Eigen::Vector3d>> initialpose;
    long bad_joints = 0;
    {
      rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
      rosbag::View view(
          bag, rosbag::TopicQuery({"/joint_states", "/nav200/reflectors", "/initialpose"}));
      for (const auto& m : view) {
        if (auto js = m.instantiate<sensor_msgs::JointState>()) {
          const auto w = nav_kalman::toWheelSample(*js, left, right);
          if (!w) {
            ++bad_joints;
            continue;
          }
          if (!in.wheels.empty() && !(w->t_s > in.wheels.back().t_s)) continue;  // repeated
          in.wheels.push_back(*w);
        } else if (auto rs = m.instantiate<nav_stack_msgs::ReflectorScan>()) {
          in.scans.push_back(nav_kalman::toScan(*rs));
        } else if (auto ip = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
          if (!initialpose)
            initialpose =
                std::make_pair(ip->header.stamp.toSec(), nav_kalman::toPose3(ip->pose.pose));
        }
      }
    }
    std::fprintf(stderr, "survey_reflectors: %s: %zu wheel samples, %zu reflector scans%s\n",
                 bag_path.c_str(), in.wheels.size(), in.scans.size(),
                 bad_joints ? (", " + std::to_string(bad_joints) + " /joint_states without " +
                               left + " and " + right)
                                  .c_str()
                            : "");
    if (in.wheels.empty())
      throw std::invalid_argument("SURVEY_NO_DATA: no /joint_states with " + left + " and " +
                                  right + " in " + bag_path);
    if (in.scans.empty())
      throw std::invalid_argument("SURVEY_NO_DATA: no /nav200/reflectors in " + bag_path +
                                  " (the NAV200 in landmark mode: nav200_mode:=reflectors)");
    std::string start_from;
    if (start) {
      in.start_pose = *start;
      in.start_t_s = in.wheels.front().t_s;
      start_from = "--start";
    } else if (initialpose) {
      in.start_t_s = initialpose->first;
      in.start_pose = initialpose->second;
      start_from = "the bag's /initialpose";
    } else if (world.has(kStart)) {
      in.start_pose = Eigen::Vector3d(world.start.x_m, world.start.y_m, world.start.yaw_rad);
      in.start_t_s = in.wheels.front().t_s;
      start_from = "the world's start";
      // The world's start is where the drive began: wheel data that begins well after the
      // NAV200's (a recorder that joined /joint_states late) begins somewhere on the drive.
      double first_scan_s = in.scans.front().stamp_s;
      for (const auto& s : in.scans) first_scan_s = std::min(first_scan_s, s.stamp_s);
      const double late_s = in.start_t_s - first_scan_s;
      if (late_s > kWheelsLateS) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%.1f s after", late_s);
        throw std::invalid_argument(
            std::string("SURVEY_NO_START: the bag's wheel data begins ") + buf +
            " its first reflector scan, so the robot was no longer at the world's start: give "
            "--start X,Y,YAW (the pose at the first /joint_states) or an /initialpose");
      }
    } else {
      throw std::invalid_argument(
          "SURVEY_NO_START: no --start, no /initialpose in the bag and no start in the world");
    }
    std::fprintf(stderr, "survey_reflectors: start (%.3f, %.3f, %.3f rad) from %s; anchors",
                 in.start_pose.x(), in.start_pose.y(), in.start_pose.z(), start_from.c_str());
    for (int id : anchors) std::fprintf(stderr, " %d", id);
    std::fprintf(stderr, "\n");

    const nav_kalman::SurveyResult res =
        nav_kalman::survey(in, nav_kalman::surveyOptionsFrom(lo), progress);

    char when[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M", std::localtime(&now));
    std::ostringstream header;
    header << "Surveyed by survey_reflectors " << when << " from " << bag_path << " (" << res.used
           << " observations, " << res.outliers << " rejected; chi2/dof " << res.reduced_chi2
           << "); sigma 1-sigma.";
    const std::string text = nav_kalman::surveyedWorldText(world_text, res, header.str());
    {
      std::ofstream f(out_path);
      f << text;
      if (!f) throw std::runtime_error("cannot write " + out_path);
    }
    {
      std::ofstream f(report + ".json");
      f << nav_kalman::surveyJson(res, bag_path, world.room, in.start_map);
      if (!f) throw std::runtime_error("cannot write " + report + ".json");
    }

    for (const auto& r : res.reflectors) {
      if (r.anchor) {
        std::printf("reflector %3d  (%8.4f, %8.4f)  anchor\n", r.id, r.position.x(),
                    r.position.y());
        continue;
      }
      std::printf(
          "reflector %3d  (%8.4f, %8.4f)  sigma %.2f / %.2f mm  %5d obs  moved %.3f m%s%s\n", r.id,
          r.position.x(), r.position.y(), 1000 * std::sqrt(r.covariance(0, 0)),
          1000 * std::sqrt(r.covariance(1, 1)), r.observations, r.moved_m, r.found ? "  NEW" : "",
          r.seen ? "" : "  NOT SEEN");
    }
    for (const auto& n : res.notes) std::fprintf(stderr, "survey_reflectors: %s\n", n.c_str());
    // Last: the world and the JSON are written, whatever the drawing does.
    std::string png;
    try {
      png = renderPng(report + ".json", report + ".png",
                      "survey of " + world_path + " from " + bag_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "survey_reflectors: wrote %s and %s.json, but the PNG: %s\n",
                   out_path.c_str(), report.c_str(), e.what());
      return 1;
    }
    std::fprintf(stderr, "survey_reflectors: wrote %s, %s.json%s\n", out_path.c_str(),
                 report.c_str(), png.empty() ? "" : (", " + png).c_str());
  } catch (const std::exception& e) {
    std::cerr << "survey_reflectors: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
