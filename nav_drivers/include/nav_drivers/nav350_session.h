// A NAV350-class device in landmark mode over a BytePort (ROS-free, CoLa-A): on every
// (re)connection the landmark state (mNEVAChangeState 3, three tries); then one landmark
// request per head revolution (mNLMDGetData with wait 1: the device answers when the head
// has completed its next revolution, so the requests follow the head without a timer).
// An answer becomes a scan: the range and bearing of each reflector with polar data
// (bearing = the device's 1/1000 deg + angle_offset_rad, in [0, 2 pi)), the device's
// global id with use_device_ids (else -1). Refusals (sFA) are warned in words, answers
// with an error code counted; neither is a scan. max_timeouts unanswered requests in a
// row close the port. Tags: NAV350_TIMEOUT, _REFUSED, _DEVICE_ERROR, _DATA_ERROR,
// _NO_POLAR, _BAD_ANSWER, _UNEXPECTED_TELEGRAM, _RECONNECT, _SKIPPED_BYTES,
// _DROPPED_TELEGRAMS, _INIT, _PORT.
#pragma once

#include <nav_drivers/device_session.h>
#include <nav_drivers/nav350_protocol.h>

#include <optional>
#include <vector>

namespace nav_drivers {

struct Nav350SessionOptions {
  double reply_timeout_s = 0.5;   ///< s, per request (more than one revolution); (0, 10]
  int max_timeouts = 5;           ///< unanswered requests in a row before reconnecting
  double angle_offset_rad = 0.0;  ///< rad, added to the device's bearings; [-7, 7]
  bool use_device_ids = false;    ///< the device's global ids (else -1: associate)
  /// Throws nav_world::ConfigError naming the field.
  void validate() const;
};

/// The reflectors of one head revolution, in the sensor frame.
struct LandmarkScan {
  std::vector<double> range_m;
  std::vector<double> bearing_rad;  ///< [0, 2 pi), counter-clockwise from the sensor's x
  std::vector<int> id;              ///< the device's global id, or -1
};

class Nav350Session final : public DeviceSession {
 public:
  Nav350Session(BytePort& port, Nav350SessionOptions options, SessionLog log = {});
  /// The next revolution's reflectors; nullopt: no scan (counted).
  std::optional<LandmarkScan> requestLandmarks();
  const Nav350SessionOptions& options() const { return options_; }

 private:
  bool initialise() override;
  void resetParser() override { parser_ = nav350::Parser{}; }
  std::map<std::string, long> parserCounts() const override;
  /// Sends `request` and waits for the sAN answer of its method or an sFA refusal.
  std::optional<nav350::Tokens> transact(const nav350::Tokens& request);

  Nav350SessionOptions options_;
  nav350::Parser parser_;
};

}  // namespace nav_drivers
