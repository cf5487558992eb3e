// sick_emulator's closed loop: nav_sim's truth over LCM.
#include "truth_feed.h"

#include <nav_world/common.h>
#include <lcm/lcm-cpp.hpp>
#include <nav_hil_lcm/sim_truth_t.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "device_loop.h"

namespace nav_hil::emulator {

nav_sim::Pose2 poseAt(const TruthSample& s, double t_s) {
  const double dt = std::clamp(t_s - s.received_s, -kMaxExtrapolationS, kMaxExtrapolationS);
  const double dth = s.omega_radps * dt, ds = s.v_mps * dt;
  return {s.pose.x + ds * std::cos(s.pose.yaw + 0.5 * dth),
          s.pose.y + ds * std::sin(s.pose.yaw + 0.5 * dth), nav_world::wrapPi(s.pose.yaw + dth)};
}

TruthFeed::TruthFeed(const std::string& lcm_url, const std::string& channel)
    : lcm_(std::make_unique<lcm::LCM>(lcm_url)) {
  if (!lcm_->good()) throw std::runtime_error("cannot open LCM URL '" + lcm_url + "'");
  lcm_->subscribeFunction<nav_hil_lcm::sim_truth_t, TruthFeed*>(
      channel,
      [](const lcm::ReceiveBuffer* /*rbuf*/, const std::string& /*channel*/,
         const nav_hil_lcm::sim_truth_t* m, TruthFeed* self) {
        const bool finite = std::isfinite(m->x_m) && std::isfinite(m->y_m) &&
                            std::isfinite(m->yaw_rad) && std::isfinite(m->v_mps) &&
                            std::isfinite(m->omega_radps);
        if (!finite) {
          ++self->malformed_;  // keep the last good sample
          return;
        }
        TruthSample s;
        s.received_s = now();
        s.sim_t_s = 1e-6 * static_cast<double>(m->utime);
        s.pose = {m->x_m, m->y_m, m->yaw_rad};
        s.v_mps = m->v_mps;
        s.omega_radps = m->omega_radps;
        std::lock_guard<std::mutex> lock(self->mutex_);
        self->latest_ = s;
        ++self->received_;
      },
      this);
  thread_ = std::thread([this] {
    while (running_) lcm_->handleTimeout(50);
  });
}

TruthFeed::~TruthFeed() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

std::optional<TruthSample> TruthFeed::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

}  // namespace nav_hil::emulator
