#include "nav_world/world.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "nav_world/common.h"

namespace nav_world {
namespace {

/// Reads one YAML mapping strictly: every key must be in `allowed`, every key of
/// `required` must be there, and each value must be a finite number.
class Mapping {
 public:
  Mapping(const YAML::Node& node, std::string where, const std::vector<std::string>& allowed,
          const std::vector<std::string>& required)
      : node_(node), where_(std::move(where)) {
    if (!node_ || !node_.IsMap()) fail("is not a mapping");
    const std::set<std::string> allowed_set(allowed.begin(), allowed.end());
    for (const auto& kv : node_) {
      const auto key = kv.first.as<std::string>();
      if (!allowed_set.count(key)) fail("unknown key '" + key + "'");
    }
    for (const auto& key : required) {
      if (!node_[key]) fail("missing key '" + key + "'");
    }
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  double number(const std::string& key) const {
    double value = 0.0;
    try {
      value = node_[key].as<double>();
    } catch (const YAML::Exception&) {
      fail("key '" + key + "' is not a number");
    }
    if (!std::isfinite(value)) fail("key '" + key + "' is not finite");
    return value;
  }

  double positive(const std::string& key) const {
    const double value = number(key);
    if (value <= 0.0) fail("key '" + key + "' must be > 0");
    return value;
  }

  double nonNegative(const std::string& key) const {
    const double value = number(key);
    if (value < 0.0) fail("key '" + key + "' must be >= 0");
    return value;
  }

  int integer(const std::string& key) const {
    const double value = number(key);
    if (value != std::floor(value) || std::abs(value) > 2e9) {
      fail("key '" + key + "' must be an integer");
    }
    return static_cast<int>(value);
  }

  bool boolean(const std::string& key) const {
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      fail("key '" + key + "' is not a boolean");
    }
    return false;
  }

  std::string text(const std::string& key) const {
    try {
      return node_[key].as<std::string>();
    } catch (const YAML::Exception&) {
      fail("key '" + key + "' is not a string");
    }
    return {};
  }

  [[noreturn]] void fail(const std::string& what) const { throw WorldError(where_ + ": " + what); }

 private:
  YAML::Node node_;
  std::string where_;
};

YAML::Node sequence(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence()) throw WorldError(where + ": is not a list");
  return node;
}

Room readRoom(const YAML::Node& node, const std::string& where) {
  const std::vector<std::string> keys{"x_min", "y_min", "x_max", "y_max"};
  const Mapping m(node, where, keys, keys);
  Room room{m.number("x_min"), m.number("y_min"), m.number("x_max"), m.number("y_max")};
  if (room.x_max_m <= room.x_min_m || room.y_max_m <= room.y_min_m) {
    m.fail("x_max/y_max must be greater than x_min/y_min");
  }
  return room;
}

Robot readRobot(const YAML::Node& node, const std::string& where) {
  const std::vector<std::string> keys{"radius",          "wheel_base",
                                      "wheel_radius",    "encoder_ticks_per_rev",
                                      "max_wheel_speed", "max_wheel_accel"};
  const Mapping m(node, where, keys, keys);
  Robot robot;
  robot.radius_m = m.positive("radius");
  robot.wheel_base_m = m.positive("wheel_base");
  robot.wheel_radius_m = m.positive("wheel_radius");
  robot.encoder_ticks_per_rev = m.integer("encoder_ticks_per_rev");
  if (robot.encoder_ticks_per_rev <= 0) m.fail("key 'encoder_ticks_per_rev' must be > 0");
  robot.max_wheel_speed_mps = m.positive("max_wheel_speed");
  robot.max_wheel_accel_mps2 = m.positive("max_wheel_accel");
  return robot;
}

Eigen::Vector2d readPoint(const YAML::Node& node, const std::string& where) {
  const Mapping m(node, where, {"x", "y"}, {"x", "y"});
  return {m.number("x"), m.number("y")};
}

Pose2 readStart(const YAML::Node& node, const std::string& where) {
  const Mapping m(node, where, {"x", "y", "yaw"}, {"x", "y", "yaw"});
  return {m.number("x"), m.number("y"), m.number("yaw")};
}

std::vector<Eigen::Vector2d> readGoalOrRoute(const YAML::Node& root, const std::string& source) {
  const bool has_goal = static_cast<bool>(root["goal"]);
  const bool has_route = static_cast<bool>(root["route"]);
  if (has_goal == has_route) {
    throw WorldError(source + ": exactly one of 'goal' and 'route' is required");
  }
  if (has_goal) return {readPoint(root["goal"], source + ": goal")};
  std::vector<Eigen::Vector2d> route;
  const auto list = sequence(root["route"], source + ": route");
  for (size_t i = 0; i < list.size(); ++i) {
    route.push_back(readPoint(list[i], source + ": route[" + std::to_string(i) + "]"));
  }
  if (route.empty()) throw WorldError(source + ": route: is empty");
  return route;
}

std::vector<Obstacle> readObstacles(const YAML::Node& node, const std::string& where) {
  std::vector<Obstacle> obstacles;
  const auto list = sequence(node, where);
  for (size_t i = 0; i < list.size(); ++i) {
    const Mapping m(list[i], where + "[" + std::to_string(i) + "]", {"x", "y", "radius", "known"},
                    {"x", "y", "radius"});
    Obstacle o;
    o.center_m = {m.number("x"), m.number("y")};
    o.radius_m = m.positive("radius");
    o.known = m.has("known") ? m.boolean("known") : false;
    obstacles.push_back(o);
  }
  return obstacles;
}

std::vector<Reflector> readReflectors(const YAML::Node& node, const std::string& where) {
  std::vector<Reflector> reflectors;
  std::set<int> ids;
  const auto list = sequence(node, where);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::vector<std::string> keys{"id", "x", "y"};
    const Mapping m(list[i], where + "[" + std::to_string(i) + "]", keys, keys);
    Reflector r{m.integer("id"), {m.number("x"), m.number("y")}};
    if (r.id < 0) m.fail("key 'id' must be >= 0");
    if (!ids.insert(r.id).second) m.fail("duplicate reflector id " + std::to_string(r.id));
    reflectors.push_back(r);
  }
  return reflectors;
}

Nav200Config readNav200(const YAML::Node& node, const std::string& where) {
  const std::vector<std::string> keys{
      "x", "y", "yaw", "rate_hz", "max_range", "range_noise_pct", "bearing_noise_deg"};
  std::vector<std::string> allowed = keys;
  allowed.emplace_back("z");
  const Mapping m(node, where, allowed, keys);
  Nav200Config c;
  c.x_m = m.number("x");
  c.y_m = m.number("y");
  c.yaw_rad = m.number("yaw");
  if (m.has("z")) c.z_m = m.number("z");
  c.rate_hz = m.positive("rate_hz");
  c.max_range_m = m.positive("max_range");
  c.range_noise_pct = m.nonNegative("range_noise_pct");
  c.bearing_noise_deg = m.nonNegative("bearing_noise_deg");
  return c;
}

SonarConfig readSonar(const YAML::Node& node, const std::string& where) {
  const Mapping m(node, where,
                  {"count", "fov_deg", "min_range", "max_range", "rate_hz", "mount_radius", "z"},
                  {});
  SonarConfig c;
  if (m.has("count")) c.count = m.integer("count");
  if (c.count < 0 || c.count > 32) m.fail("key 'count' must be a whole number 0 .. 32");
  if (m.has("fov_deg")) c.fov_rad = m.positive("fov_deg") * kRadPerDeg;
  if (m.has("min_range")) c.min_range_m = m.nonNegative("min_range");
  if (m.has("max_range")) c.max_range_m = m.positive("max_range");
  if (c.max_range_m <= c.min_range_m) m.fail("key 'max_range' must be greater than min_range");
  if (m.has("rate_hz")) c.rate_hz = m.positive("rate_hz");
  if (m.has("mount_radius")) c.mount_radius_m = m.nonNegative("mount_radius");
  if (m.has("z")) c.z_m = m.number("z");
  return c;
}

LaserConfig readLaser(const YAML::Node& node, const std::string& where) {
  const Mapping m(node, where, {"x", "z", "rate_hz", "resolution_deg", "max_range", "noise_sigma"},
                  {});
  LaserConfig c;
  if (m.has("x")) c.x_m = m.number("x");
  if (m.has("z")) c.z_m = m.number("z");
  if (m.has("rate_hz")) c.rate_hz = m.positive("rate_hz");
  if (m.has("resolution_deg")) {
    const double deg = m.number("resolution_deg");
    if (std::abs(deg - 0.5) > 1e-9 && std::abs(deg - 1.0) > 1e-9) {
      m.fail("key 'resolution_deg' must be 0.5 or 1");
    }
    c.resolution_rad = (std::abs(deg - 0.5) <= 1e-9 ? 0.5 : 1.0) * kRadPerDeg;
  }
  if (m.has("max_range")) c.max_range_m = m.positive("max_range");
  if (m.has("noise_sigma")) c.noise_sigma_m = m.nonNegative("noise_sigma");
  return c;
}

void readSensors(const YAML::Node& node, const std::string& where, World* world) {
  if (!node.IsMap()) throw WorldError(where + ": is not a mapping");
  for (const auto& kv : node) {
    const auto name = kv.first.as<std::string>();
    const std::string sub = where + "." + name;
    if (name == "nav200") {
      world->nav200 = readNav200(kv.second, sub);
    } else if (name == "sonar") {
      world->sonar = readSonar(kv.second, sub);
    } else if (name == "lms291") {
      world->laser = readLaser(kv.second, sub);
    } else if (name == "encoders") {
      if (!kv.second.IsMap()) throw WorldError(sub + ": is not a mapping");
      std::vector<std::string> keys;
      for (const auto& item : kv.second) keys.push_back(item.first.as<std::string>());
      const Mapping m(kv.second, sub, keys, {});
      auto& values = world->sensor_sections[name];
      for (const auto& key : keys) values[key] = m.number(key);
    } else {
      throw WorldError(where + ": unknown key '" + name + "'");
    }
  }
}

std::vector<Disturbance> readDisturbances(const YAML::Node& node, const std::string& where) {
  std::vector<Disturbance> out;
  const auto list = sequence(node, where);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap() || !list[i]["kind"]) throw WorldError(w + ": missing key 'kind'");
    const auto kind = list[i]["kind"].as<std::string>();
    Disturbance d;
    if (kind == "measurement_offset") {
      const std::vector<std::string> keys{"t", "kind", "duration", "offset"};
      const Mapping m(list[i], w, keys, keys);
      d.kind = Disturbance::Kind::kMeasurementOffset;
      d.t_s = m.nonNegative("t");
      d.duration_s = m.positive("duration");
      d.offset_m = m.number("offset");
    } else if (kind == "pose_jump") {
      const std::vector<std::string> keys{"t", "kind", "dx", "dy", "dyaw_deg"};
      const Mapping m(list[i], w, keys, keys);
      d.kind = Disturbance::Kind::kPoseJump;
      d.t_s = m.nonNegative("t");
      d.dx_m = m.number("dx");
      d.dy_m = m.number("dy");
      d.dyaw_rad = m.number("dyaw_deg") * kPi / 180.0;
    } else if (kind == "reflector_move") {
      const std::vector<std::string> keys{"t", "kind", "id", "dx", "dy"};
      const Mapping m(list[i], w, keys, keys);
      d.kind = Disturbance::Kind::kReflectorMove;
      d.t_s = m.nonNegative("t");
      d.reflector_id = static_cast<int>(m.nonNegative("id"));
      d.dx_m = m.number("dx");
      d.dy_m = m.number("dy");
    } else if (kind == "reflector_remove") {
      const std::vector<std::string> keys{"t", "kind", "id"};
      const Mapping m(list[i], w, keys, keys);
      d.kind = Disturbance::Kind::kReflectorRemove;
      d.t_s = m.nonNegative("t");
      d.reflector_id = static_cast<int>(m.nonNegative("id"));
    } else {
      throw WorldError(w + ": unknown kind '" + kind +
                       "' (measurement_offset, pose_jump, reflector_move or reflector_remove)");
    }
    out.push_back(d);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Disturbance& a, const Disturbance& b) { return a.t_s < b.t_s; });
  return out;
}

World parseRoot(const YAML::Node& root, unsigned sections, unsigned optional_sections,
                const std::string& source) {
  if (!root.IsMap()) throw WorldError(source + ": the world is not a YAML mapping");
  World world;
  world.source = source;
  const auto wanted = [&](Section s, const char* key) {
    if (!(sections & s)) return false;
    if (root[key]) {
      world.sections_read |= s;
      return true;
    }
    if (optional_sections & s) return false;
    throw WorldError(source + ": missing section '" + key + "'");
  };
  if (wanted(kRoom, "room")) world.room = readRoom(root["room"], source + ": room");
  if (wanted(kRobot, "robot")) world.robot = readRobot(root["robot"], source + ": robot");
  if (wanted(kStart, "start")) world.start = readStart(root["start"], source + ": start");
  if (sections & kGoal) {
    if (root["goal"] || root["route"] || !(optional_sections & kGoal)) {
      world.route = readGoalOrRoute(root, source);
      world.sections_read |= kGoal;
    }
  }
  if (wanted(kObstacles, "obstacles")) {
    world.obstacles = readObstacles(root["obstacles"], source + ": obstacles");
  }
  if (wanted(kReflectors, "reflectors")) {
    world.reflectors = readReflectors(root["reflectors"], source + ": reflectors");
  }
  if (wanted(kSensors, "sensors")) readSensors(root["sensors"], source + ": sensors", &world);
  if (wanted(kDisturbances, "disturbances")) {
    world.disturbances = readDisturbances(root["disturbances"], source + ": disturbances");
  }
  return world;
}

}  // namespace

Pose2 sonarMount(const SonarConfig& sonar, int i) {
  const double a = -kPi / 2 + kPi * (i + 0.5) / sonar.count;
  return {sonar.mount_radius_m * std::cos(a), sonar.mount_radius_m * std::sin(a), a};
}

bool Room::contains(const Eigen::Vector2d& p, double margin_m) const {
  return p.x() >= x_min_m + margin_m && p.x() <= x_max_m - margin_m &&
         p.y() >= y_min_m + margin_m && p.y() <= y_max_m - margin_m;
}

void checkKeys(const std::map<std::string, double>& values, const std::vector<std::string>& allowed,
               const std::vector<std::string>& required, const std::string& name,
               const std::string& source) {
  for (const auto& kv : values) {
    if (std::find(allowed.begin(), allowed.end(), kv.first) == allowed.end()) {
      throw WorldError(source + ": sensors." + name + ": unknown key '" + kv.first + "'");
    }
  }
  for (const auto& key : required) {
    if (!values.count(key)) {
      throw WorldError(source + ": sensors." + name + ": missing key '" + key + "'");
    }
  }
}

World parseWorld(const std::string& yaml_text, unsigned sections, unsigned optional_sections,
                 const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldError(source + ": not valid YAML: " + e.what());
  }
  try {
    return parseRoot(root, sections, optional_sections, source);
  } catch (const YAML::Exception& e) {
    throw WorldError(source + ": " + e.what());
  }
}

std::vector<Disturbance> parseDisturbances(const std::string& yaml, const std::string& where) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw WorldError(where + ": not YAML: " + e.what());
  }
  return readDisturbances(node, where);
}

World loadWorld(const std::string& path, unsigned sections, unsigned optional_sections) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  return parseWorld(text.str(), sections, optional_sections, path);
}

}  // namespace nav_world
