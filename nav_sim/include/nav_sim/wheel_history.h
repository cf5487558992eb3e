// The wheel speeds a hardware-in-the-loop simulator drives the robot with (ROS-free).
//
// The microcontroller emulator integrates its motor model at 1 kHz, counts the encoders
// from it, and sends the motors' speeds at 200 Hz, each stamped with the wall time it was
// measured at. The simulator moves the robot with them, step by step. Held at the newest
// sample and taken at the start of a 2 ms step, the robot's motion ran about 4 ms behind
// the motion the encoders counted (half the 5 ms between samples, half the step, the
// delivery): after each speed-up, the odometry led the truth by 4 ms of travel, 1.9 mm at
// 0.5 m/s, and the localizer was judged against a truth that the wheels never drove.
// WheelHistory gives the speeds at a wall time from the samples around it (linear between
// the two samples that bracket it, or extrapolated from the two newest for at most one
// more interval of theirs; held when there is only one sample, or the two newest are far
// apart: a stall, or the first command).
#pragma once

#include <cstddef>
#include <deque>

namespace nav_sim {

class WheelHistory {
 public:
  struct Speeds {
    double left_mps = 0.0, right_mps = 0.0;
  };

  /// Samples further apart than this (s) are not interpolated between or extrapolated.
  static constexpr double kMaxGapS = 0.05;
  /// At most this many samples are kept (10 s of the emulator's 200 Hz).
  static constexpr size_t kMaxSamples = 2000;

  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  /// The newest sample's wall time (s); samples must come in order of it (one older than
  /// the newest is taken at the newest's time).
  double newestWallS() const { return samples_.empty() ? 0.0 : samples_.back().wall_s; }

  /// A sample measured at wall time wall_s (s).
  void add(double wall_s, double left_mps, double right_mps);

  /// The speeds at wall time wall_s; samples two before the newest one measured by then
  /// are dropped (the wall times asked for must not go back). Zero without samples.
  Speeds at(double wall_s);

 private:
  struct Sample {
    double wall_s, left, right;
  };
  std::deque<Sample> samples_;
};

}  // namespace nav_sim
