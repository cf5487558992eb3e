// The stack's simulator (ROS-free): a differential-drive robot in a room of round
// obstacles, with the paper's sensors: wheel encoders, the NAV200 laser navigator (head
// turning once per scan, each reflector seen at the instant the head passes it; also its
// positioning-mode pose with a quality), an ultrasonic ring, the LMS291 scanner, and the
// Fig. 7 disturbances. Seeded and deterministic: the same world, seed and command
// sequence give the same outputs, bit for bit.
//
// Frames: map (world), base_link (robot), sensor frames mounted on base_link. Angles
// REP 103 (counter-clockwise positive); bearings in [0, 2 pi).
#pragma once

#include <nav_world/world.h>
#include <Eigen/Core>

#include <random>
#include <string>
#include <utility>
#include <vector>

namespace nav_sim {

struct SimOptions {
  double physics_dt_s = 0.001;     ///< integration step
  double encoder_rate_hz = 100.0;  ///< /joint_states, /odom
  double slip_sigma = 0.0;         ///< relative sigma of ground vs wheel motion per step
  /// The left wheel's true radius relative to the world's wheel_radius, minus 1 (0.005:
  /// 0.5 % larger): the ground moves that much more than odometry assumes.
  double left_wheel_radius_error = 0.0;
  unsigned seed = 1;
  // NAV200 (the world's sensors.nav200 gives rate, range, noise and mount)
  /// Landmark mode labels reflectors; false (default): id = -1, as a device without a
  /// landmark layout reports them (the localizer matches the constellation to the map).
  bool nav200_report_ids = false;
  double nav200_pose_sigma_m = 0.005;  ///< positioning mode pose noise
  double nav200_pose_sigma_rad = 0.002;
  // The sensors' geometry, rates, ranges and noise are the world's (sensors.sonar,
  // sensors.lms291, sensors.nav200: nav_world::World), not options.
  // The obstacle oracle (obstacle_oracle, hardware in the loop): obstacles become known
  // when this close to the robot (front half), instead of nav_tangent's detection.
  double sighting_range_m = 1.0;
  // Hardware in the loop: the commands are the true rim speeds of emulated motors (which
  // have their own dynamics), applied as they are, without the acceleration limit.
  bool wheels_follow_command = false;
};

/// `base` with the simulator's own keys of sensors.encoders (rate_hz, slip_sigma,
/// left_wheel_radius_error) read
/// from the world; throws nav_world::WorldError naming a bad key.
SimOptions simOptionsFromWorld(const nav_world::World& world, SimOptions base);

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

struct WheelState {
  double t_s;
  double left_rad, right_rad;      ///< encoder angle (quantised), cumulative
  double left_radps, right_radps;  ///< from the encoder counts over the last period
  Pose2 odom;                      ///< odom->base_link by integrating the encoders
  double v_mps, omega_radps;       ///< odometry twist
};

struct Nav200Scan {
  double stamp_s;  ///< head at bearing 0
  double scan_time_s;
  std::vector<double> range_m, bearing_rad;
  std::vector<int> id;
};

struct Nav200Pose {
  double t_s;
  Pose2 sensor;  ///< nav200_link in map
  int quality;   ///< reflectors visible (0: invalid)
};

struct SonarReading {
  double t_s;
  int index;
  double range_m;  ///< REP 117: +inf nothing within max range, -inf too close
};

struct LaserScanData {
  double t_s;  ///< end of the scan
  double scan_time_s;
  std::vector<float> ranges;  ///< REP 117; beam i at -pi/2 + i * resolution
};

/// Mount of sonar i on base_link (x, y, yaw): nav_world::sonarMount.
Pose2 sonarMount(const nav_world::SonarConfig& sonar, int i);

class Simulator {
 public:
  Simulator(const nav_world::World& world, SimOptions options);

  /// Wheel rim speeds to aim for (m/s); limited to the robot's speed and acceleration (with
  /// wheels_follow_command: the wheels' true speeds, taken as they are).
  void command(double left_mps, double right_mps);
  /// Advances physics and sensors by dt_s (in physics_dt_s steps).
  void step(double dt_s);

  double time() const { return t_; }
  const Pose2& truth() const { return truth_; }
  double trueSpeed() const { return 0.5 * (left_ + right_); }
  /// The turn rate of the wheels' rim speeds (rad/s; the ground's differs by the slip).
  double trueTurnRate() const { return (right_ - left_) / world_.robot.wheel_base_m; }
  const nav_world::World& world() const { return world_; }
  /// Moves the robot to `pose` (map) at once, unseen by the encoders: for a simulator that
  /// follows another's robot (nav_hil's sick_emulator, closed loop on nav_sim's truth).
  void place(const Pose2& pose);
  /// The NAV200's positioning-mode pose now (nav200_link in map, with the pose noise and
  /// the Fig. 7 offset; quality 0 below three reflectors in view), as the periodic output
  /// takePoses() gives at the device's rate; for a device answering a request at once.
  Nav200Pose nav200PoseNow();
  /// One more disturbance (t_s in sim time; one already due applies at the next step).
  void addDisturbance(const nav_world::Disturbance& d);
  const SimOptions& options() const { return options_; }
  /// Obstacles not known in advance that were seen so far (index into
  /// world().obstacles), in the order first seen.
  const std::vector<int>& sighted() const { return sighted_; }
  bool sightingsChanged() { return std::exchange(sightings_changed_, false); }

  // Outputs since the last call, oldest first.
  std::vector<WheelState> takeWheels() { return std::exchange(wheels_out_, {}); }
  std::vector<Nav200Scan> takeScans() { return std::exchange(scans_out_, {}); }
  std::vector<Nav200Pose> takePoses() { return std::exchange(poses_out_, {}); }
  std::vector<SonarReading> takeSonar() { return std::exchange(sonar_out_, {}); }
  std::vector<LaserScanData> takeLaser() { return std::exchange(laser_out_, {}); }
  void enableLaser(bool on) { laser_on_ = on; }

  /// Mount of sonar i on base_link (x, y, yaw).
  Pose2 sonarMount(int i) const;

 private:
  void physics(double dt);
  void sensors(double t0, double t1);
  void nav200Head(double t0, double t1);
  double castRay(const Eigen::Vector2d& from, double angle, double max_range) const;
  bool occluded(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  Eigen::Vector2d sensorPosition(const Pose2& pose) const;
  double measurementOffset(double t) const;

  nav_world::World world_;
  SimOptions options_;
  nav_world::Nav200Config nav200_;
  std::mt19937_64 rng_;
  double t_ = 0.0;
  Pose2 truth_;
  Pose2 truth_before_;           ///< at the start of the physics step now being sensed
  double left_ = 0, right_ = 0;  ///< wheel rim speeds now
  double target_left_ = 0, target_right_ = 0;
  double left_angle_ = 0, right_angle_ = 0;  ///< true wheel angles
  long left_ticks_prev_ = 0, right_ticks_prev_ = 0;
  Pose2 odom_;
  size_t next_disturbance_ = 0;
  double next_encoder_t_ = 0, next_sonar_t_ = 0, next_laser_t_ = 0, next_pose_t_ = 0;
  double scan_start_t_ = 0;
  Nav200Scan scan_;
  std::vector<int> sighted_;
  std::vector<bool> is_sighted_;
  bool sightings_changed_ = false;
  bool laser_on_ = true;
  std::vector<WheelState> wheels_out_;
  std::vector<Nav200Scan> scans_out_;
  std::vector<Nav200Pose> poses_out_;
  std::vector<SonarReading> sonar_out_;
  std::vector<LaserScanData> laser_out_;
};

}  // namespace nav_sim
