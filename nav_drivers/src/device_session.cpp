#include "nav_drivers/device_session.h"

#include <nav_world/common.h>

#include <chrono>
#include <exception>
#include <utility>

namespace nav_drivers {
namespace {

constexpr int kReadSliceMs = 20;  ///< how long one read waits: the reaction time to stop()
constexpr size_t kReadMax = 1024;

}  // namespace

void validateExchange(const std::string& who, double reply_timeout_s, int max_timeouts) {
  if (!(reply_timeout_s > 0.0 && reply_timeout_s <= 10.0)) {
    throw nav_world::ConfigError(who + ": reply_timeout_s not in (0, 10]");
  }
  if (max_timeouts < 1) throw nav_world::ConfigError(who + ": max_timeouts below 1");
}

DeviceSession::DeviceSession(BytePort& port, std::string prefix, double reply_timeout_s,
                             int max_timeouts, SessionLog log)
    : port_(port),
      prefix_(std::move(prefix)),
      reply_timeout_s_(reply_timeout_s),
      max_timeouts_(max_timeouts),
      log_(std::move(log)) {}

bool DeviceSession::connect() {
  connected_ = false;
  timeouts_ = 0;
  port_.close();
  try {
    port_.open();
  } catch (const std::exception& e) {
    warn("PORT", e.what());
    count("RECONNECT");
    return false;
  }
  for (const auto& [tag, n] : parserCounts()) parser_base_[tag] += n;
  resetParser();
  if (!initialise()) {
    port_.close();
    count("RECONNECT");
    return false;
  }
  connected_ = true;
  return true;
}

std::map<std::string, long> DeviceSession::counts() const {
  std::map<std::string, long> out = counts_;
  for (const auto& [tag, n] : parserCounts()) {
    const auto base = parser_base_.find(tag);
    out[prefix_ + "_" + tag] = n + (base == parser_base_.end() ? 0 : base->second);
  }
  return out;
}

bool DeviceSession::exchange(const std::vector<uint8_t>& request,
                             const std::function<bool(const uint8_t*, size_t)>& feed) {
  if (stopping_ || !port_.write(request)) return false;
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(reply_timeout_s_));
  while (!stopping_ && port_.isOpen() && Clock::now() < deadline) {
    const auto bytes = port_.read(kReadMax, kReadSliceMs);
    if (!bytes.empty() && feed(bytes.data(), bytes.size())) return true;
  }
  return false;
}

void DeviceSession::unanswered(bool timed_out) {
  if (timed_out) count("TIMEOUT");
  if (++timeouts_ < max_timeouts_) return;
  warn("TIMEOUT",
       std::to_string(max_timeouts_) + " requests in a row unanswered or refused: reconnecting");
  port_.close();
  connected_ = false;
  timeouts_ = 0;
}

void DeviceSession::count(const std::string& tag) { ++counts_[prefix_ + "_" + tag]; }

void DeviceSession::warn(const std::string& tag, const std::string& text) {
  if (log_) log_(prefix_ + "_" + tag, text);
}

bool DeviceSession::setupFailed(const std::string& what) {
  warn("INIT", "no answer to " + what);
  return false;
}

}  // namespace nav_drivers
