// The world file of the nav stack (../shared/SPEC.md, "World files"): one loader for the
// planner, the localizer and the simulator. ROS-free; YAML through yaml-cpp.
//
// Units: metres, radians, seconds; every position is in the map frame.
//
// A tool asks for the sections it needs. Sections it does not ask for are not checked
// (other tools own them); inside a section it reads, a missing or unknown key is an
// error that names the file, the section and the key.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav_world/common.h"

namespace nav_world {

/// Thrown for a world file that cannot be used: unreadable, bad YAML, a missing or
/// unknown key, a value of the wrong type or out of range. what() names the key.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< REP 103: counter-clockwise from the map x axis
  Eigen::Vector2d position() const { return {x_m, y_m}; }
};

struct Room {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;
  /// True when p lies inside the room shrunk by margin_m on every side.
  bool contains(const Eigen::Vector2d& p, double margin_m = 0.0) const;
};

struct Robot {
  double radius_m = 0.0;      ///< safety radius r_R of the paper
  double wheel_base_m = 0.0;  ///< distance between the wheel contact points
  double wheel_radius_m = 0.0;
  int encoder_ticks_per_rev = 0;
  double max_wheel_speed_mps = 0.0;  ///< at the rim
  double max_wheel_accel_mps2 = 0.0;
};

struct Obstacle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;  ///< r_B, not inflated
  bool known = false;     ///< in the map from the start (else found by the sensors)
};

struct Reflector {
  int id = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

/// sensors.nav200: the laser navigator's mounting on base_link and its noise.
struct Nav200Config {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double z_m = 1.2;  ///< height of the scanning head (tf and the URDF only)
  double rate_hz = 8.0;
  double max_range_m = 28.0;
  double range_noise_pct = 0.0;  ///< uniform +-pct of the range
  double bearing_noise_deg = 0.0;
};

/// sensors.sonar: the ultrasonic ring, `count` transducers spread evenly over the front
/// 180 deg at `mount_radius_m` from the robot's centre, each looking outwards. The values
/// here are the world format's defaults for keys a file leaves out (nav_world/README.md);
/// no other place in the stack holds the ring's geometry.
struct SonarConfig {
  int count = 12;        ///< 0 .. 32 (0: no ultrasonic ring)
  double fov_rad = 0.5;  ///< full cone angle of each transducer (key fov_deg)
  double min_range_m = 0.05;
  double max_range_m = 3.0;
  double rate_hz = 10.0;  ///< sweeps per second
  double mount_radius_m = 0.2;
  double z_m = 0.3;  ///< height (tf and the URDF only)
};

/// sensors.lms291: the laser scanner, on the robot's axis `x_m` ahead of the centre,
/// looking forwards, 180 deg. Defaults as for SonarConfig.
struct LaserConfig {
  double x_m = 0.1;
  double z_m = 0.4;  ///< height (tf and the URDF only)
  double rate_hz = 75.0;
  double resolution_rad = kPi / 180.0;  ///< 0.5 or 1 deg (key resolution_deg)
  double max_range_m = 8.0;
  double noise_sigma_m = 0.01;
};

/// Where transducer i (0 = rightmost, count - 1 = leftmost) sits on base_link.
Pose2 sonarMount(const SonarConfig& sonar, int i);

struct Disturbance {
  enum class Kind { kMeasurementOffset, kPoseJump, kReflectorMove, kReflectorRemove };
  double t_s = 0.0;
  Kind kind = Kind::kMeasurementOffset;
  // kMeasurementOffset: NAV200 data offset by offset_m (along map x) for duration_s.
  double duration_s = 0.0;
  double offset_m = 0.0;
  // kPoseJump: the true pose jumps against odometry (wheel slip).
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dyaw_rad = 0.0;
  // kReflectorMove: reflector `reflector_id` moves by (dx_m, dy_m) (knocked); the map is
  // not told. kReflectorRemove: it is gone (covered, taken down).
  int reflector_id = 0;
};

/// Sections a tool reads. Combine with |.
enum Section : unsigned {
  kRoom = 1u << 0,
  kRobot = 1u << 1,
  kStart = 1u << 2,
  kGoal = 1u << 3,  ///< `goal` or `route` (exactly one of them)
  kObstacles = 1u << 4,
  kReflectors = 1u << 5,
  kSensors = 1u << 6,
  kDisturbances = 1u << 7,
};

struct World {
  std::string source;  ///< file it came from (for messages)
  Room room;
  Robot robot;
  Pose2 start;
  /// Points to visit in order; the last is the goal. `goal: {x, y}` gives one point.
  std::vector<Eigen::Vector2d> route;
  std::vector<Obstacle> obstacles;
  std::vector<Reflector> reflectors;
  std::optional<Nav200Config> nav200;  ///< sensors.nav200, when present
  SonarConfig sonar;                   ///< sensors.sonar (the defaults when absent)
  LaserConfig laser;                   ///< sensors.lms291 (the defaults when absent)
  /// sensors.encoders (the simulator's own keys: rate_hz, slip_sigma), as numbers by key;
  /// their reader checks them with checkKeys().
  std::map<std::string, std::map<std::string, double>> sensor_sections;
  std::vector<Disturbance> disturbances;
  unsigned sections_read = 0;  ///< the sections found and read (Section bits)
  bool has(Section s) const { return (sections_read & s) != 0; }

  Eigen::Vector2d goal() const { return route.back(); }
};

/// Throws WorldError when `values` (section `name` of `source`) has a key outside
/// `allowed` or lacks one of `required`.
void checkKeys(const std::map<std::string, double>& values, const std::vector<std::string>& allowed,
               const std::vector<std::string>& required, const std::string& name,
               const std::string& source);

/// Loads `path`, reading `sections` (required unless listed in `optional_sections`).
/// Throws WorldError naming the file, section and key on any problem.
World loadWorld(const std::string& path, unsigned sections, unsigned optional_sections = 0);

/// Disturbances written as in a world file's `disturbances` section, e.g.
/// "[{t: 0.0, kind: pose_jump, dx: 0.3, dy: 0.0, dyaw_deg: 10.0}]" (a YAML sequence);
/// sorted by t. Throws WorldError, naming `where`, on a bad key or value.
std::vector<Disturbance> parseDisturbances(const std::string& yaml, const std::string& where);

/// Same, from YAML text (tests, and worlds that arrive as a parameter).
World parseWorld(const std::string& yaml_text, unsigned sections, unsigned optional_sections = 0,
                 const std::string& source = "<string>");

}  // namespace nav_world
