// How sick_emulator's simulator moves on.
#include "sim_motion.h"

#include "device_loop.h"

namespace nav_hil::emulator {

SimMotion::SimMotion(nav_sim::Simulator& sim, const TruthFeed* feed)
    : sim_(sim), feed_(feed), start_s_(now()) {
  if (!feed_) sim_.command(0.1, 0.2);  // a slow left circle of 0.6 m radius
}

void SimMotion::advanceTo(double t) {
  if (t <= sim_t_) return;
  const auto sample = feed_ ? feed_->latest() : std::nullopt;
  if (sample) {
    // The robot is placed where the truth has it at the start of the step and moves on as
    // it moves now, so that it is where the truth has it at t. A longer gap (the loop was
    // held up) is first crossed by the robot on its own.
    if (t - sim_t_ > kMaxExtrapolationS) {
      sim_.step(t - kMaxExtrapolationS - sim_t_);
      sim_t_ = t - kMaxExtrapolationS;
    }
    sim_.place(poseAt(*sample, start_s_ + sim_t_));
    // Unless the feed is late: then it stands where the truth last had it.
    const bool late = start_s_ + t - sample->received_s > kMaxExtrapolationS;
    const double half_b = 0.5 * sim_.world().robot.wheel_base_m;
    const double v = late ? 0.0 : sample->v_mps, w = late ? 0.0 : sample->omega_radps;
    sim_.command(v - w * half_b, v + w * half_b);
  }
  sim_.step(t - sim_t_);
  sim_t_ = t;
}

}  // namespace nav_hil::emulator
