// The byte stream a device session talks over (ROS-free): a serial port on the robot
// (SerialLink), a fake in the unit tests. One thread uses a port at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nav_drivers {

class BytePort {
 public:
  virtual ~BytePort() = default;
  /// (Re)opens the port; throws std::runtime_error naming the port and the reason.
  virtual void open() = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Up to `max` bytes that arrive within timeout_ms; empty on a timeout. A port that
  /// vanished closes itself and returns empty.
  virtual std::vector<uint8_t> read(size_t max, int timeout_ms) = 0;
  /// Writes all bytes; false (and the port closed) when the port is gone.
  virtual bool write(const std::vector<uint8_t>& bytes) = 0;
  /// What to call the port in messages: "/dev/ttyS0".
  virtual std::string name() const = 0;
};

}  // namespace nav_drivers
