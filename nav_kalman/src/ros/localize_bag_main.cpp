// rosrun nav_kalman localize_bag IN.bag OUT.bag --world W.yaml [--config FILE.yaml ...]
//                                [--param NAME:=VALUE ...]
//
// Runs the localizer (the nodelet's own pipeline) over a recorded bag as fast as it can:
// /joint_states, /nav200/reflectors, /nav200/pose and /initialpose in bag order; writes
// /pose and /pose_predicted to OUT.bag, stamped as the live node stamps them (header stamp
// = the odometry stamp; bag time = header stamp). No ROS master needed. Two runs on the
// same input write the same poses, bit for bit.
//
// Parameters: the nodelet's, read as the nodelet reads them (nav_ros_util::ParamLoader,
// the same checks and messages): the --config files in order (default: the shipped
// config/localizer.yaml, which the launch file loads), then --world as world_file, then
// each --param. Errors: one line on stderr; exit 2 for a wrong command line, 1 otherwise.
#include <nav_ros_util/ros/param_file.h>
#include <ros/package.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline.h"

namespace {

constexpr char kUsage[] =
    "usage: localize_bag IN.bag OUT.bag --world W.yaml [--config FILE.yaml ...] "
    "[--param NAME:=VALUE ...]";

constexpr char kHelp[] =
    "\n\nReplays a recorded run through the localizer's pipeline, as the nodelet runs it, and\n"
    "writes /pose and /pose_predicted to OUT.bag. No ROS master needed.\n\n"
    "  --world W.yaml       the nav_world file (sets world_file)\n"
    "  --config FILE.yaml   a parameter file of the nodelet's (NAME: VALUE, as\n"
    "                       config/localizer.yaml); several are applied in order, a later\n"
    "                       one overriding an earlier one key by key. Default: the shipped\n"
    "                       $(rospack find nav_kalman)/config/localizer.yaml, which\n"
    "                       localizer.launch loads. A --config replaces that default: pass\n"
    "                       it first to override some keys of it.\n"
    "  --param NAME:=VALUE  one parameter, after the files and --world; VALUE is YAML\n"
    "                       (0.5, true, always, '1' for a string), e.g.\n"
    "                       --param nav200_pose_mode:=always\n\n"
    "Unknown keys, wrong types and values out of range are errors, as in the nodelet.\n"
    "Exit status: 0 poses written, 1 an error (or no pose), 2 a wrong command line.";

struct Source {
  std::string name;            ///< for messages: the file, --world or --param NAME:=VALUE
  std::string file;            ///< a parameter file to read, or "" (then `params`)
  XmlRpc::XmlRpcValue params;  ///< the keys it sets
};

struct Args {
  std::string in, out;
  std::vector<Source> sources;  ///< in the order they apply
  bool shipped_config = true;   ///< no --config: config/localizer.yaml goes first
  bool help = false;
};

struct UsageError {
  std::string what;
};

Source paramArgument(const std::string& arg) {
  const size_t sep = arg.find(":=");
  if (sep == std::string::npos) throw UsageError{"--param '" + arg + "' is not NAME:=VALUE"};
  const std::string name = arg.substr(0, sep);
  if (name.empty() || name.front() == '/' || name.back() == '/' ||
      name.find_first_of(" \t~") != std::string::npos)
    throw UsageError{"--param '" + arg + "': '" + name + "' is not a parameter name"};
  Source s{"--param " + arg, "", nav_ros_util::emptyParams()};
  try {
    nav_ros_util::setParam(&s.params, name,
                           nav_ros_util::parseParamValue(arg.substr(sep + 2), name));
  } catch (const nav_ros_util::ParamError& e) {
    throw UsageError{"--param '" + arg + "': " + e.what()};
  }
  return s;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg == "--world" && has_value) {
      Source s{"--world", "", {}};
      s.params["world_file"] = std::string(argv[++i]);
      a.sources.push_back(s);
    } else if (arg == "--config" && has_value) {
      a.shipped_config = false;
      ++i;
      a.sources.push_back({argv[i], argv[i], {}});
    } else if (arg == "--param" && has_value) {
      a.sources.push_back(paramArgument(argv[++i]));
    } else if (!arg.empty() && arg[0] != '-' && a.in.empty()) {
      a.in = arg;
    } else if (!arg.empty() && arg[0] != '-' && a.out.empty()) {
      a.out = arg;
    } else {
      throw UsageError{"unexpected argument '" + arg + "'"};
    }
  }
  if (!a.help && (a.in.empty() || a.out.empty()))
    throw UsageError{"IN.bag and OUT.bag are required"};
  return a;
}

// The shipped parameter file, found through the package path (the source folder in a
// devel space, share/nav_kalman when installed).
std::string shippedConfig() {
  const std::string share = ros::package::getPath("nav_kalman");
  if (share.empty())
    throw std::runtime_error(
        "package nav_kalman not found (source the workspace's setup.bash), so neither is its "
        "config/localizer.yaml: pass --config FILE.yaml");
  return share + "/config/localizer.yaml";
}

// The nodelet's private namespace as the sources set it, in order; `origin` gets the
// source that set each top-level key last.
XmlRpc::XmlRpcValue parameters(std::vector<Source>* sources,
                               std::map<std::string, std::string>* origin) {
  XmlRpc::XmlRpcValue params = nav_ros_util::emptyParams();
  for (auto& s : *sources) {
    if (!s.file.empty()) s.params = nav_ros_util::loadParamFile(s.file);
    nav_ros_util::mergeParams(&params, s.params);
    for (const auto& member : s.params) (*origin)[member.first] = s.name;
  }
  return params;
}

// Runs the pipeline over IN, writes OUT; returns the number of poses written.
long replay(nav_kalman::LocalizerPipeline* pipeline, const std::string& in,
            const std::string& out) {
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
      if (const auto est = pipeline->onJointState(*msg)) {
        output.write("/pose", est->pose.header.stamp, est->pose);
        output.write("/pose_predicted", est->pose.header.stamp, est->predicted);
        ++poses;
      }
    } else if (m.getTopic() == "/nav200/reflectors") {
      if (const auto msg = m.instantiate<nav_stack_msgs::ReflectorScan>()) pipeline->onScan(*msg);
    } else if (m.getTopic() == "/nav200/pose") {
      if (const auto msg = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>())
        pipeline->onNav200Pose(*msg);
    } else if (m.getTopic() == "/initialpose") {
      if (const auto msg = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>())
        pipeline->onInitialPose(*msg);
    }
  }
  output.close();
  return poses;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    args = parseArgs(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "localize_bag: " << e.what << " (" << kUsage << ")" << std::endl;
    return 2;
  }
  if (args.help) {
    std::cout << kUsage << kHelp << std::endl;
    return 0;
  }
  try {
    ros::Time::init();
    if (args.shipped_config) {
      const std::string path = shippedConfig();
      args.sources.insert(args.sources.begin(), Source{path, path, {}});
    }
    std::map<std::string, std::string> origin;
    nav_ros_util::ParamLoader loader(parameters(&args.sources, &origin), "", "KALMAN_PARAM");
    if (!origin.count("world_file")) {
      std::cerr << "localize_bag: no world file: --world W.yaml (" << kUsage << ")" << std::endl;
      return 2;
    }
    nav_kalman::PipelineOptions options;
    try {
      options = nav_kalman::loadOptions(loader);
    } catch (const nav_ros_util::ParamError& e) {
      // The nodelet's message, and where the key was set.
      const auto from = origin.find(e.key());
      if (from == origin.end()) throw;
      throw nav_ros_util::ParamError(std::string(e.what()) + " (from " + from->second + ")",
                                     e.key());
    }
    nav_kalman::LocalizerPipeline pipeline(options);
    const long poses = replay(&pipeline, args.in, args.out);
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
