#include "nav_drivers/nav200_session.h"

#include <nav_world/common.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace nav_drivers {
namespace {

constexpr int kSetupAttempts = 3;
constexpr int kFullQuality = 100;

}  // namespace

void Nav200SessionOptions::validate() const {
  auto fail = [](const std::string& what) {
    throw nav_world::ConfigError("Nav200SessionOptions: " + what);
  };
  validateExchange("Nav200SessionOptions", reply_timeout_s, max_timeouts);
  if (min_quality < 0 || min_quality > kFullQuality) fail("min_quality not in 0..100");
  if (!(pose_sigma_m > 0.0) || !std::isfinite(pose_sigma_m)) fail("pose_sigma_m not > 0");
  if (!(pose_sigma_rad > 0.0) || !std::isfinite(pose_sigma_rad)) fail("pose_sigma_rad not > 0");
  for (const auto& r : reflectors) {
    // The device takes int32 millimetres.
    if (!std::isfinite(r.x_m) || !std::isfinite(r.y_m) || std::abs(r.x_m) > 2e6 ||
        std::abs(r.y_m) > 2e6) {
      fail("reflector " + std::to_string(r.number) + " outside +-2000 km");
    }
  }
}

Nav200Session::Nav200Session(BytePort& port, Nav200SessionOptions options, SessionLog log)
    : DeviceSession(port, "NAV200", options.reply_timeout_s, options.max_timeouts, std::move(log)),
      options_(std::move(options)) {
  options_.validate();
}

std::map<std::string, long> Nav200Session::parserCounts() const {
  return {{"BAD_BCC", parser_.badChecksums()}, {"SKIPPED_BYTES", parser_.skippedBytes()}};
}

std::optional<nav200::Telegram> Nav200Session::transact(const nav200::Telegram& request) {
  std::optional<nav200::Telegram> reply;
  exchange(nav200::encode(request), [&](const uint8_t* bytes, size_t n) {
    for (auto& t : parser_.feed(bytes, n)) {
      if (t.function == 'E') {
        if (const auto e = nav200::decodeError(t)) warn("DEVICE_ERROR", nav200::describe(*e));
        count("DEVICE_ERROR");
        reply = std::move(t);
        return true;
      }
      if (t.mode == request.mode) {
        reply = std::move(t);
        return true;
      }
      count("UNEXPECTED_TELEGRAM");
    }
    return false;
  });
  return reply;
}

bool Nav200Session::expect(const nav200::Telegram& request, const char* what) {
  for (int attempt = 0; attempt < kSetupAttempts; ++attempt) {
    const auto r = transact(request);
    if (r && r->function == request.function) return true;
    if (!port().isOpen()) return false;
  }
  return setupFailed(what);
}

bool Nav200Session::initialise() {
  if (!expect(nav200::standbyRequest(), "standby")) return false;
  if (!options_.reflectors.empty()) {
    if (!expect(nav200::downloadModeRequest(), "download mode")) return false;
    for (const auto& r : options_.reflectors) {
      const auto request = nav200::downloadReflectorRequest(0, r.number, r.x_m, r.y_m);
      if (!expect(request, "reflector")) return false;
    }
  }
  return expect(nav200::positioningModeRequest(), "positioning mode");
}

std::optional<Nav200Fix> Nav200Session::requestPosition(double speed_mps) {
  const double v = std::isfinite(speed_mps) ? speed_mps : 0.0;
  const auto request =
      options_.use_speed
          ? nav200::positionWithSpeedRequest(v * std::cos(heading_rad_), v * std::sin(heading_rad_))
          : nav200::positionRequest();
  const auto reply = transact(request);
  if (!reply) {
    unanswered();
    return std::nullopt;
  }
  const auto p = nav200::decodePosition(*reply);
  // An error telegram (counted and warned in transact) is no position: a device that
  // only answers with errors is reconnected like a silent one.
  if (!p) {
    unanswered(false);
    return std::nullopt;
  }
  answered();
  char text[128];
  if (p->quality == nav200::kQualityNoPosition || p->quality == nav200::kQualityInvalid) {
    count("INVALID");
    std::snprintf(text, sizeof(text), "no position (quality flag 0x%02X, %d reflectors)",
                  p->quality, p->reflectors);
    warn("INVALID", text);
    return std::nullopt;
  }
  if (!p->valid() || p->quality < options_.min_quality) {
    count("LOW_QUALITY");
    std::snprintf(text, sizeof(text), "quality %d (min %d), %d reflectors: not published",
                  p->quality, options_.min_quality, p->reflectors);
    warn("LOW_QUALITY", text);
    return std::nullopt;
  }
  heading_rad_ = p->heading_rad;
  const double scale = static_cast<double>(kFullQuality) / std::max(1, p->quality);
  Nav200Fix fix;
  fix.x_m = p->x_m;
  fix.y_m = p->y_m;
  fix.heading_rad = p->heading_rad;
  fix.quality = p->quality;
  fix.reflectors = p->reflectors;
  fix.sigma_m = options_.pose_sigma_m * scale;
  fix.sigma_rad = options_.pose_sigma_rad * scale;
  return fix;
}

}  // namespace nav_drivers
