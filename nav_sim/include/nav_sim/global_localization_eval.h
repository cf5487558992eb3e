// Global localization in the simulator (ROS-free, as fast as it can run): nav_kalman's
// localizer, never given a pose, on the simulator's encoders and unlabelled NAV200 scans
// (id = -1, as a device without a landmark layout reports them), through a sequence of
// episodes. Each episode starts with an event and then drives a gentle arc:
//
//   start   the run begins at a random pose (the localizer has nothing)
//   jump    the true pose jumps 0.3 m (towards the room's centre) and 10 deg against
//           odometry: wheel slip, a pushed robot (Fig. 7 (b))
//   kidnap  the robot is lifted and set down at a random pose anywhere in the room
//
// and measures how soon the estimate is right again, and whether a wrong estimate is ever
// published with a covariance that claims it is right. Issue 19's targets: first pose
// within 1 s of the first scan with 3 or more reflectors in view, recovery from the jump
// within 0.5 s, from a kidnap within 2 s, never overconfident; in a symmetric room the
// ambiguity reported and no wrong lock.
#pragma once

#include <nav_world/world.h>

#include <optional>
#include <string>
#include <vector>

namespace nav_sim {

struct GlobalEvalOptions {
  unsigned seed = 1;
  int rounds = 3;           ///< each round: one jump episode, then one kidnap episode
  double episode_s = 4.0;   ///< length of every episode
  double speed_mps = 0.15;  ///< along the arc
  /// The simulator's wheel slip; nullopt: the world's (sensors.encoders), as the rest of
  /// the odometry (the left wheel's radius error, whole ticks) is.
  std::optional<double> slip_sigma;
  double wall_margin_m = 1.0;  ///< random poses at least this far inside the walls
  double jump_m = 0.3;
  double jump_deg = 10.0;
  /// Right: position within correct_m and heading within correct_deg of the truth.
  double correct_m = 0.02;
  double correct_deg = 1.0;
  /// Overconfident: position error above wrong_m while the covariance's 3 sigma (largest
  /// axis) is below it.
  double wrong_m = 0.10;
};

struct EpisodeResult {
  enum class Kind { kStart, kJump, kKidnap };
  Kind kind = Kind::kStart;
  double t_s = 0.0;  ///< sim time of the event
  /// After the event (s): the end of the first scan with 3 or more reflectors, the
  /// localizer's first pose (start only), and from when on the estimate stays right to the
  /// episode's end (negative: never).
  double view_s = -1.0;
  double first_pose_s = -1.0;
  double correct_s = -1.0;
  /// The last instant after the event at which the published estimate was overconfident
  /// (negative: never), and its error then.
  double overconfident_s = -1.0;
  double overconfident_error_m = 0.0;
  double max_error_m = 0.0;  ///< over the episode, while a pose was published
  /// The fewest reflectors in a whole scan within the jump target's 0.5 s after the event
  /// (fewer than 3: no localizer can find the pose from unlabelled reflectors by then).
  int fewest_in_view = 0;
};

const char* toString(EpisodeResult::Kind kind);

struct GlobalEvalResult {
  std::vector<EpisodeResult> episodes;
  long ambiguous_reports = 0;  ///< KALMAN_AMBIGUOUS_POSE
  long prior_resolved = 0;     ///< ... of them decided by the estimate (a jump's twins)
  long recoveries = 0;
  long global_matches = 0;
  double scan_period_s = 0.125;  ///< the NAV200's, for the overconfidence grace
};

/// Runs the episodes on `world` (its start, goal and disturbances are not used; its
/// obstacles stay, hiding reflectors, and random poses keep clear of them). Throws
/// std::invalid_argument on options that make no sense, std::runtime_error when no random
/// pose fits in the room.
GlobalEvalResult evaluateGlobalLocalization(const nav_world::World& world,
                                            const GlobalEvalOptions& options);

}  // namespace nav_sim
