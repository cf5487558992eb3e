// A SICK NAV200 in positioning mode over a BytePort (ROS-free): the setup on every
// (re)connection (standby, the reflector table in download mode, positioning mode, each
// answered in kind, three tries each), then position requests, with the robot's speed
// ('P','v') or without ('P','P'). A reply becomes a fix whose sigmas grow as the quality
// falls (quality 100: the configured sigmas; 50: twice them); no position (0xFE, 0xFF),
// too few reflectors or a quality below min_quality is counted and warned, not a fix.
// Error telegrams are warned in words. max_timeouts requests in a row without a position
// (no answer, or an error telegram) close the port (connect() again). The last fix's
// heading, along which the speed is sent, is kept over a reconnect. Tags: NAV200_TIMEOUT, _INVALID,
// _LOW_QUALITY, _DEVICE_ERROR, _UNEXPECTED_TELEGRAM, _RECONNECT, _BAD_BCC, _SKIPPED_BYTES, _INIT,
// _PORT.
#pragma once

#include <nav_drivers/device_session.h>
#include <nav_drivers/nav200_protocol.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace nav_drivers {

struct Nav200SessionOptions {
  struct Reflector {
    uint8_t number = 0;
    double x_m = 0.0, y_m = 0.0;  ///< in the reflector map (the world's map frame)
  };
  double reply_timeout_s = 0.5;       ///< s, per request; (0, 10]
  int max_timeouts = 5;               ///< unanswered requests in a row before reconnecting
  int min_quality = 30;               ///< 0..100: below, a reply is not a fix
  double pose_sigma_m = 0.005;        ///< m, the position's sigma at quality 100
  double pose_sigma_rad = 0.002;      ///< rad, the heading's sigma at quality 100
  bool use_speed = true;              ///< 'P','v' with the speed (else 'P','P')
  std::vector<Reflector> reflectors;  ///< downloaded on every connection (layer 0); may be empty
  /// Throws nav_world::ConfigError naming the field.
  void validate() const;
};

/// The sensor's pose in the reflector map, with the sigmas its quality implies.
struct Nav200Fix {
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;
  int quality = 0, reflectors = 0;
  double sigma_m = 0.0, sigma_rad = 0.0;
};

class Nav200Session final : public DeviceSession {
 public:
  Nav200Session(BytePort& port, Nav200SessionOptions options, SessionLog log = {});
  /// One position request. speed_mps: the robot's forward speed, sent (with use_speed) as
  /// a velocity along the last fix's heading. nullopt: no usable fix (counted).
  std::optional<Nav200Fix> requestPosition(double speed_mps);
  const Nav200SessionOptions& options() const { return options_; }

 private:
  bool initialise() override;
  void resetParser() override { parser_ = nav200::Parser{}; }
  std::map<std::string, long> parserCounts() const override;
  /// Sends `request` and waits for the reply of its mode or an error telegram.
  std::optional<nav200::Telegram> transact(const nav200::Telegram& request);
  /// `request` until the device answers it in kind, at most three times.
  bool expect(const nav200::Telegram& request, const char* what);

  Nav200SessionOptions options_;
  nav200::Parser parser_;
  double heading_rad_ = 0.0;  ///< the last fix's
};

}  // namespace nav_drivers
