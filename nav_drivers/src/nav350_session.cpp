#include "nav_drivers/nav350_session.h"

#include <nav_world/common.h>

#include <cmath>
#include <string>
#include <utility>

namespace nav_drivers {
namespace {

constexpr int kSetupAttempts = 3;
constexpr double kRadPerMilliDeg = nav_world::kRadPerDeg / 1000.0;
constexpr double kMetresPerMm = 1e-3;

}  // namespace

void Nav350SessionOptions::validate() const {
  auto fail = [](const std::string& what) {
    throw nav_world::ConfigError("Nav350SessionOptions: " + what);
  };
  validateExchange("Nav350SessionOptions", reply_timeout_s, max_timeouts);
  if (!(angle_offset_rad >= -7.0 && angle_offset_rad <= 7.0)) {
    fail("angle_offset_rad not in [-7, 7]");
  }
}

Nav350Session::Nav350Session(BytePort& port, Nav350SessionOptions options, SessionLog log)
    : DeviceSession(port, "NAV350", options.reply_timeout_s, options.max_timeouts, std::move(log)),
      options_(options) {
  options_.validate();
}

std::map<std::string, long> Nav350Session::parserCounts() const {
  return {{"SKIPPED_BYTES", parser_.skippedBytes()},
          {"DROPPED_TELEGRAMS", parser_.droppedTelegrams()}};
}

std::optional<nav350::Tokens> Nav350Session::transact(const nav350::Tokens& request) {
  std::optional<nav350::Tokens> answer;
  exchange(nav350::encode(request), [&](const uint8_t* bytes, size_t n) {
    for (auto& t : parser_.feed(bytes, n)) {
      if (const auto code = nav350::decodeRefusal(t)) {
        warn("DEVICE_ERROR", request[1] + " refused: " + nav350::describeError(*code));
        count("REFUSED");
        answer = std::move(t);
        return true;
      }
      if (t.size() >= 2 && t[0] == "sAN" && t[1] == request[1]) {
        answer = std::move(t);
        return true;
      }
      count("UNEXPECTED_TELEGRAM");
    }
    return false;
  });
  return answer;
}

bool Nav350Session::initialise() {
  for (int attempt = 0; attempt < kSetupAttempts; ++attempt) {
    const auto r = transact(nav350::changeStateRequest(nav350::kStateLandmark));
    if (r) {
      if (const auto a = nav350::decodeChangeState(*r)) {
        if (a->error == 0 && a->state == nav350::kStateLandmark) return true;
        warn("INIT", "landmark state refused (error " + std::to_string(a->error) + ", state " +
                         std::to_string(a->state) + ")");
      }
    }
    if (!port().isOpen()) return false;
  }
  return setupFailed("the landmark state request");
}

std::optional<LandmarkScan> Nav350Session::requestLandmarks() {
  const auto reply = transact(nav350::landmarkDataRequest(true, 0));
  if (!reply) {
    unanswered();
    return std::nullopt;
  }
  answered();
  const auto d = nav350::decodeLandmarkData(*reply);
  if (!d) {
    if (!nav350::decodeRefusal(*reply)) {
      count("BAD_ANSWER");
      warn("BAD_ANSWER", "a landmark answer that does not decode: skipped");
    }
    return std::nullopt;
  }
  if (d->error != 0) {
    count("DATA_ERROR");
    warn("DATA_ERROR",
         "landmark data with error code " + std::to_string(d->error) + ": not published");
    return std::nullopt;
  }
  LandmarkScan scan;
  for (const auto& f : d->reflectors) {
    if (!f.has_polar || f.dist_mm <= 0) {
      count("NO_POLAR");  // a reflector without range and bearing is no use here
      continue;
    }
    scan.range_m.push_back(static_cast<double>(f.dist_mm) * kMetresPerMm);
    scan.bearing_rad.push_back(nav_world::wrapTwoPi(
        static_cast<double>(f.phi_mdeg) * kRadPerMilliDeg + options_.angle_offset_rad));
    scan.id.push_back(options_.use_device_ids && f.has_optional ? static_cast<int>(f.global_id)
                                                                : -1);
  }
  return scan;
}

}  // namespace nav_drivers
