// What the SICK device sessions share (ROS-free): the port, opening it again after it
// vanished, the bounded wait for an answer, the count of unanswered requests that closes
// the port, and the tagged counters and warnings that the driver's diagnostics and log
// show. A session is used by one thread; stop() may be called from any thread: it ends
// the wait under way within one read slice (20 ms) and every later one (shutdown).
#pragma once

#include <nav_drivers/byte_port.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace nav_drivers {

/// A warning for the log: a tag ("NAV200_TIMEOUT") and the sentence after it.
using SessionLog = std::function<void(const std::string& tag, const std::string& text)>;

/// The exchange options every session has: reply_timeout_s in (0, 10] s, max_timeouts
/// >= 1. Throws nav_world::ConfigError naming `who` and the field.
void validateExchange(const std::string& who, double reply_timeout_s, int max_timeouts);

class DeviceSession {
 public:
  virtual ~DeviceSession() = default;
  DeviceSession(const DeviceSession&) = delete;
  DeviceSession& operator=(const DeviceSession&) = delete;

  /// Opens the port when it is closed and sets the device up. false: not connected (the
  /// reason counted and logged); call again after the reconnect period.
  bool connect();
  /// Set up and the port still open.
  bool connected() const { return connected_ && port_.isOpen(); }
  /// Shutting down: the wait under way and every later one end at once.
  void stop() { stopping_ = true; }
  /// Every counter by tag, the parsers' byte counts included (summed over reconnects).
  std::map<std::string, long> counts() const;
  const std::string& prefix() const { return prefix_; }
  BytePort& port() { return port_; }

 protected:
  /// prefix: "NAV200" or "NAV350", the start of every tag.
  DeviceSession(BytePort& port, std::string prefix, double reply_timeout_s, int max_timeouts,
                SessionLog log);
  /// The device's setup after the port opened (the parsers are fresh).
  virtual bool initialise() = 0;
  /// A fresh parser; its counts so far are added to the totals first.
  virtual void resetParser() = 0;
  /// The parser's own counts by tag (without the prefix): "BAD_BCC", "SKIPPED_BYTES".
  virtual std::map<std::string, long> parserCounts() const = 0;

  /// Writes `request`, then feeds what arrives to `feed` until it returns true (an answer)
  /// or reply_timeout_s passes, the port closes or stop() is called. false: no answer.
  bool exchange(const std::vector<uint8_t>& request,
                const std::function<bool(const uint8_t*, size_t)>& feed);
  /// An answered request: the count of unanswered ones starts again.
  void answered() { timeouts_ = 0; }
  /// A request without a usable answer: a timeout (counted as such) or, timed_out false,
  /// a refusal; max_timeouts of them in a row close the port.
  void unanswered(bool timed_out = true);
  void count(const std::string& tag);
  void warn(const std::string& tag, const std::string& text);
  /// A setup step that got no usable answer: warned ("NAV200_INIT: no answer to standby"),
  /// false.
  bool setupFailed(const std::string& what);

 private:
  BytePort& port_;
  std::string prefix_;
  double reply_timeout_s_;
  int max_timeouts_;
  SessionLog log_;
  bool connected_ = false;
  int timeouts_ = 0;
  std::atomic<bool> stopping_{false};
  std::map<std::string, long> counts_;
  std::map<std::string, long> parser_base_;  ///< parser counts before the last reset
};

}  // namespace nav_drivers
