#include "nav_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nav_world/common.h>

namespace nav_sim {
namespace {

using nav_world::kPi;
using nav_world::wrapPi;
using nav_world::wrapTwoPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// First positive distance along the ray from p in direction u to circle (c, r), or inf.
double rayCircle(const Eigen::Vector2d& p, const Eigen::Vector2d& u, const Eigen::Vector2d& c,
                 double r) {
  const Eigen::Vector2d f = p - c;
  const double b = f.dot(u);
  const double disc = b * b - (f.squaredNorm() - r * r);
  if (disc < 0.0) return kInf;
  const double s = std::sqrt(disc);
  const double t0 = -b - s, t1 = -b + s;
  if (t0 > 0.0) return t0;
  if (t1 > 0.0) return 0.0;  // inside the circle
  return kInf;
}

}  // namespace

SimOptions simOptionsFromWorld(const nav_world::World& world, SimOptions o) {
  auto get = [&](const char* section, const char* key, double* value) {
    const auto s = world.sensor_sections.find(section);
    if (s == world.sensor_sections.end()) return;
    const auto v = s->second.find(key);
    if (v != s->second.end()) *value = v->second;
  };
  auto check = [&](const char* section, const std::vector<std::string>& keys) {
    const auto s = world.sensor_sections.find(section);
    if (s != world.sensor_sections.end())
      nav_world::checkKeys(s->second, keys, {}, section, world.source);
  };
  check("encoders", {"rate_hz", "slip_sigma", "left_wheel_radius_error"});
  get("encoders", "rate_hz", &o.encoder_rate_hz);
  get("encoders", "slip_sigma", &o.slip_sigma);
  get("encoders", "left_wheel_radius_error", &o.left_wheel_radius_error);
  if (!(o.encoder_rate_hz > 0)) {
    throw nav_world::WorldError(world.source + ": sensors.encoders: rate_hz must be > 0");
  }
  if (!(o.slip_sigma >= 0)) {
    throw nav_world::WorldError(world.source + ": sensors.encoders: slip_sigma must be >= 0");
  }
  if (!(std::abs(o.left_wheel_radius_error) <= 0.1)) {
    throw nav_world::WorldError(
        world.source + ": sensors.encoders: left_wheel_radius_error must be in [-0.1, 0.1]");
  }
  return o;
}

Simulator::Simulator(const nav_world::World& world, SimOptions options)
    : world_(world), options_(options), rng_(options.seed) {
  if (!world_.nav200)
    throw nav_world::WorldError(world_.source + ": sensors.nav200 is required by the simulator");
  for (const auto& d : world_.disturbances) {
    if (d.kind != nav_world::Disturbance::Kind::kReflectorMove &&
        d.kind != nav_world::Disturbance::Kind::kReflectorRemove)
      continue;
    const bool known =
        std::any_of(world_.reflectors.begin(), world_.reflectors.end(),
                    [&](const nav_world::Reflector& r) { return r.id == d.reflector_id; });
    if (!known)
      throw nav_world::WorldError(world_.source + ": disturbances: no reflector " +
                                  std::to_string(d.reflector_id) + " to move or remove");
  }
  nav200_ = *world_.nav200;
  truth_ = Pose2{world_.start.x_m, world_.start.y_m, world_.start.yaw_rad};
  truth_before_ = truth_;
  // Known obstacles are in the map (the planner reads them from the world file); the
  // others are reported once sighted.
  is_sighted_.assign(world_.obstacles.size(), false);
  for (size_t i = 0; i < world_.obstacles.size(); ++i) is_sighted_[i] = world_.obstacles[i].known;
  scan_.stamp_s = 0.0;
  scan_.scan_time_s = 1.0 / nav200_.rate_hz;
}

void Simulator::command(double left_mps, double right_mps) {
  // Hardware in the loop: the emulated motors' true speeds, whatever they are (their
  // controller may drive them past the world's max_wheel_speed for a while; clamped here,
  // the robot turned 2 % less than its encoders counted on Fig. 8's turn on the spot).
  const double vmax = options_.wheels_follow_command ? std::numeric_limits<double>::infinity()
                                                     : world_.robot.max_wheel_speed_mps;
  target_left_ = std::isfinite(left_mps) ? std::clamp(left_mps, -vmax, vmax) : 0.0;
  target_right_ = std::isfinite(right_mps) ? std::clamp(right_mps, -vmax, vmax) : 0.0;
}

void Simulator::addDisturbance(const nav_world::Disturbance& d) {
  // Among those not applied yet, in time order.
  auto& list = world_.disturbances;
  const auto at =
      std::upper_bound(list.begin() + static_cast<long>(next_disturbance_), list.end(), d.t_s,
                       [](double t, const nav_world::Disturbance& x) { return t < x.t_s; });
  list.insert(at, d);
}

void Simulator::place(const Pose2& pose) { truth_ = Pose2{pose.x, pose.y, wrapPi(pose.yaw)}; }

Nav200Pose Simulator::nav200PoseNow() {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector2d ps = sensorPosition(truth_);
  int visible = 0;
  for (const auto& r : world_.reflectors) {
    if ((r.position_m - ps).norm() <= nav200_.max_range_m && !occluded(ps, r.position_m)) ++visible;
  }
  const double offset = measurementOffset(t_);
  return Nav200Pose{
      t_,
      {ps.x() + offset + options_.nav200_pose_sigma_m * n(rng_),
       ps.y() + options_.nav200_pose_sigma_m * n(rng_),
       wrapPi(truth_.yaw + nav200_.yaw_rad + options_.nav200_pose_sigma_rad * n(rng_))},
      visible >= 3 ? visible : 0};
}

void Simulator::step(double dt_s) {
  const int n = std::max(1, static_cast<int>(std::lround(dt_s / options_.physics_dt_s)));
  const double dt = dt_s / n;
  for (int i = 0; i < n; ++i) {
    const double t0 = t_;
    truth_before_ = truth_;
    physics(dt);
    t_ = t0 + dt;
    sensors(t0, t_);
  }
}

void Simulator::physics(double dt) {
  // (1) Wheel speeds follow the command within the acceleration limit.
  //     (Hardware in the loop: the command is the emulated motor's true speed.)
  if (options_.wheels_follow_command) {
    left_ = target_left_;
    right_ = target_right_;
  } else {
    const double max_step = world_.robot.max_wheel_accel_mps2 * dt;
    left_ += std::clamp(target_left_ - left_, -max_step, max_step);
    right_ += std::clamp(target_right_ - right_, -max_step, max_step);
  }
  const double r = world_.robot.wheel_radius_m, b = world_.robot.wheel_base_m;
  left_angle_ += left_ * dt / r;
  right_angle_ += right_ * dt / r;
  // (2) Ground motion (eq. 3-5): the left wheel's true radius off by
  //     left_wheel_radius_error, both wheels slipping by slip_sigma.
  double dl = left_ * dt * (1.0 + options_.left_wheel_radius_error), dr = right_ * dt;
  if (options_.slip_sigma > 0.0) {
    std::normal_distribution<double> slip(0.0, options_.slip_sigma);
    dl *= 1.0 + slip(rng_);
    dr *= 1.0 + slip(rng_);
  }
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / b;
  truth_.x += ds * std::cos(truth_.yaw + 0.5 * dth);
  truth_.y += ds * std::sin(truth_.yaw + 0.5 * dth);
  truth_.yaw = wrapPi(truth_.yaw + dth);
  // (3) Fig. 7 (b): the true pose jumps against odometry.
  while (next_disturbance_ < world_.disturbances.size() &&
         world_.disturbances[next_disturbance_].t_s <= t_ + dt) {
    const auto& d = world_.disturbances[next_disturbance_++];
    if (d.kind == nav_world::Disturbance::Kind::kPoseJump) {
      truth_.x += d.dx_m;
      truth_.y += d.dy_m;
      truth_.yaw = wrapPi(truth_.yaw + d.dyaw_rad);
      truth_before_ = truth_;  // the head sees the robot where it landed, not on the way
    }
    // The map's troubles (issue 22): a reflector knocked or taken away.
    auto& refl = world_.reflectors;
    for (auto it = refl.begin(); it != refl.end(); ++it) {
      if (it->id != d.reflector_id) continue;
      if (d.kind == nav_world::Disturbance::Kind::kReflectorMove) {
        it->position_m += Eigen::Vector2d(d.dx_m, d.dy_m);
      } else if (d.kind == nav_world::Disturbance::Kind::kReflectorRemove) {
        refl.erase(it);
      }
      break;
    }
  }
}

Eigen::Vector2d Simulator::sensorPosition(const Pose2& p) const {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {p.x + c * nav200_.x_m - s * nav200_.y_m, p.y + s * nav200_.x_m + c * nav200_.y_m};
}

double Simulator::measurementOffset(double t) const {
  double offset = 0.0;
  for (const auto& d : world_.disturbances) {
    if (d.kind == nav_world::Disturbance::Kind::kMeasurementOffset && t >= d.t_s &&
        t < d.t_s + d.duration_s) {
      offset += d.offset_m;
    }
  }
  return offset;
}

bool Simulator::occluded(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  for (const auto& o : world_.obstacles) {
    const double t = std::clamp((o.center_m - a).dot(ab) / len2, 0.0, 1.0);
    if ((a + t * ab - o.center_m).norm() < o.radius_m) return true;
  }
  return false;
}

double Simulator::castRay(const Eigen::Vector2d& from, double angle, double max_range) const {
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
  double best = kInf;
  for (const auto& o : world_.obstacles)
    best = std::min(best, rayCircle(from, u, o.center_m, o.radius_m));
  const auto& room = world_.room;
  if (u.x() > 1e-12) best = std::min(best, (room.x_max_m - from.x()) / u.x());
  if (u.x() < -1e-12) best = std::min(best, (room.x_min_m - from.x()) / u.x());
  if (u.y() > 1e-12) best = std::min(best, (room.y_max_m - from.y()) / u.y());
  if (u.y() < -1e-12) best = std::min(best, (room.y_min_m - from.y()) / u.y());
  return best <= max_range ? best : kInf;
}

Pose2 sonarMount(const nav_world::SonarConfig& sonar, int i) {
  const nav_world::Pose2 m = nav_world::sonarMount(sonar, i);
  return {m.x_m, m.y_m, m.yaw_rad};
}

Pose2 Simulator::sonarMount(int i) const { return nav_sim::sonarMount(world_.sonar, i); }

void Simulator::nav200Head(double t0, double t1) {
  const double period = 1.0 / nav200_.rate_hz;
  // The head turns counter-clockwise once per period; a reflector is seen at the instant
  // the head passes its bearing, from where the sensor is at that instant: the robot's pose
  // is interpolated over the step (a robot spinning at 2.5 rad/s turns 2.5 mrad in a 1 ms
  // step, more than the bearing noise), and a step that crosses the end of a revolution is
  // split there (what the head sees after it belongs to the next scan, at its bearing).
  const Pose2& p0 = truth_before_;
  const Pose2& p1 = truth_;
  const double dyaw = wrapPi(p1.yaw - p0.yaw);
  const auto pose_at = [&](double t) {
    const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    return Pose2{p0.x + s * (p1.x - p0.x), p0.y + s * (p1.y - p0.y), wrapPi(p0.yaw + s * dyaw)};
  };
  const double offset = measurementOffset(t1);  // Fig. 7 (a): the data as if from elsewhere
  const auto bearing_from = [&](const Pose2& p, const Eigen::Vector2d& r) {
    const Eigen::Vector2d d = r - (sensorPosition(p) + Eigen::Vector2d(offset, 0.0));
    return wrapTwoPi(std::atan2(d.y(), d.x()) - p.yaw - nav200_.yaw_rad);
  };
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double ta = t0;;) {
    const double end = scan_start_t_ + period;
    const double tb = std::min(t1, end);
    const double aa = 2.0 * kPi * (ta - scan_start_t_) / period;
    const double ab = 2.0 * kPi * (tb - scan_start_t_) / period;
    const Pose2 pa = pose_at(ta), pb = pose_at(tb);
    for (const auto& r : world_.reflectors) {
      // The bearing ahead of the head at both ends (within half a turn): seen when it
      // changes sign from >= 0 to < 0. The head turns 50 rad/s, the robot far slower.
      const double da = wrapPi(bearing_from(pa, r.position_m) - aa);
      const double db = wrapPi(bearing_from(pb, r.position_m) - ab);
      if (!(da >= 0.0 && db < 0.0)) continue;
      const double frac = da / (da - db);
      const Pose2 p = pose_at(ta + frac * (tb - ta));
      const Eigen::Vector2d ps = sensorPosition(p);
      const double range = (r.position_m - (ps + Eigen::Vector2d(offset, 0.0))).norm();
      if (range > nav200_.max_range_m || occluded(ps, r.position_m)) continue;
      scan_.range_m.push_back(range * (1.0 + nav200_.range_noise_pct / 100.0 * unit(rng_)));
      // The bearing is the head's angle when it saw the reflector, counted from the start
      // of the revolution: the noise does not wrap it (a 2*pi - 0.001 near the start would
      // put the observation at the revolution's end, 125 ms later), and it stays 1 urad
      // below 2*pi, more than float32's rounding in the message.
      const double head = aa + frac * (ab - aa);
      const double bearing = head + wrapPi(bearing_from(p, r.position_m) - head) +
                             nav200_.bearing_noise_deg * kPi / 180.0 * unit(rng_);
      scan_.bearing_rad.push_back(std::clamp(bearing, 0.0, 2.0 * kPi - 1e-6));
      scan_.id.push_back(options_.nav200_report_ids ? r.id : -1);
    }
    if (t1 < end - 1e-12) break;
    scans_out_.push_back(scan_);
    scan_start_t_ = end;
    scan_ = Nav200Scan{};
    scan_.stamp_s = scan_start_t_;
    scan_.scan_time_s = period;
    ta = end;
    if (!(t1 > ta + 1e-12)) break;
  }
}

void Simulator::sensors(double t0, double t1) {
  nav200Head(t0, t1);
  const double eps = 1e-9;
  if (t1 + eps >= next_encoder_t_) {
    // Encoders: whole ticks; velocity from the counts over the period; odometry from them.
    const double period = 1.0 / options_.encoder_rate_hz;
    const double per_tick = 2.0 * kPi / world_.robot.encoder_ticks_per_rev;
    const long lt = static_cast<long>(std::floor(left_angle_ / per_tick));
    const long rt = static_cast<long>(std::floor(right_angle_ / per_tick));
    const double r = world_.robot.wheel_radius_m, b = world_.robot.wheel_base_m;
    const double dl = r * per_tick * static_cast<double>(lt - left_ticks_prev_);
    const double dr = r * per_tick * static_cast<double>(rt - right_ticks_prev_);
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / b;
    odom_.x += ds * std::cos(odom_.yaw + 0.5 * dth);
    odom_.y += ds * std::sin(odom_.yaw + 0.5 * dth);
    odom_.yaw = wrapPi(odom_.yaw + dth);
    const bool first = next_encoder_t_ == 0.0;
    WheelState w{t1,
                 static_cast<double>(lt) * per_tick,
                 static_cast<double>(rt) * per_tick,
                 first ? 0.0 : per_tick * static_cast<double>(lt - left_ticks_prev_) / period,
                 first ? 0.0 : per_tick * static_cast<double>(rt - right_ticks_prev_) / period,
                 odom_,
                 first ? 0.0 : ds / period,
                 first ? 0.0 : dth / period};
    wheels_out_.push_back(w);
    left_ticks_prev_ = lt;
    right_ticks_prev_ = rt;
    next_encoder_t_ += period;
    // Oracle sightings: obstacles close in front become known.
    for (size_t i = 0; i < world_.obstacles.size(); ++i) {
      if (is_sighted_[i]) continue;
      const Eigen::Vector2d d = world_.obstacles[i].center_m - Eigen::Vector2d(truth_.x, truth_.y);
      const double angle = std::abs(wrapPi(std::atan2(d.y(), d.x()) - truth_.yaw));
      if (d.norm() - world_.obstacles[i].radius_m <= options_.sighting_range_m &&
          angle <= kPi / 2) {
        is_sighted_[i] = true;
        sighted_.push_back(static_cast<int>(i));
        sightings_changed_ = true;
      }
    }
  }
  if (t1 + eps >= next_pose_t_) {
    // NAV200 positioning mode: its own pose and the number of reflectors it sees.
    const Nav200Pose p = nav200PoseNow();
    poses_out_.push_back(p);
    next_pose_t_ += 1.0 / nav200_.rate_hz;
  }
  if (t1 + eps >= next_sonar_t_) {
    for (int i = 0; i < world_.sonar.count; ++i) {
      const Pose2 m = sonarMount(i);
      const double c = std::cos(truth_.yaw), s = std::sin(truth_.yaw);
      const Eigen::Vector2d p(truth_.x + c * m.x - s * m.y, truth_.y + s * m.x + c * m.y);
      const double dir = truth_.yaw + m.yaw, half = 0.5 * world_.sonar.fov_rad;
      // Cone model: the nearest echo within the cone (walls by three rays, circles whole).
      double range = std::min(
          {castRay(p, dir - half, kInf), castRay(p, dir, kInf), castRay(p, dir + half, kInf)});
      for (const auto& o : world_.obstacles) {
        const Eigen::Vector2d d = o.center_m - p;
        const double dist = d.norm();
        if (dist <= o.radius_m) {
          range = 0.0;
          continue;
        }
        const double off = std::abs(wrapPi(std::atan2(d.y(), d.x()) - dir));
        if (off <= half + std::asin(std::min(1.0, o.radius_m / dist)))
          range = std::min(range, dist - o.radius_m);
      }
      if (range < world_.sonar.min_range_m)
        range = -kInf;
      else if (range > world_.sonar.max_range_m)
        range = kInf;
      sonar_out_.push_back({t1, i, range});
    }
    next_sonar_t_ += 1.0 / world_.sonar.rate_hz;
  }
  if (t1 + eps >= next_laser_t_) {
    if (laser_on_) {
      LaserScanData scan{t1, 1.0 / world_.laser.rate_hz, {}};
      const double c = std::cos(truth_.yaw), s = std::sin(truth_.yaw);
      const Eigen::Vector2d p(truth_.x + c * world_.laser.x_m, truth_.y + s * world_.laser.x_m);
      std::normal_distribution<double> noise(0.0, world_.laser.noise_sigma_m);
      const int beams = static_cast<int>(std::lround(kPi / world_.laser.resolution_rad)) + 1;
      scan.ranges.reserve(static_cast<size_t>(beams));
      for (int i = 0; i < beams; ++i) {
        const double range = castRay(p, truth_.yaw - kPi / 2 + i * world_.laser.resolution_rad,
                                     world_.laser.max_range_m);
        scan.ranges.push_back(
            static_cast<float>(std::isfinite(range) ? range + noise(rng_) : range));
      }
      laser_out_.push_back(std::move(scan));
    }
    next_laser_t_ += 1.0 / world_.laser.rate_hz;
  }
}

}  // namespace nav_sim
