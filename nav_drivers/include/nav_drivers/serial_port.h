// A POSIX serial port (ROS-free): raw 8N1 at a standard baud rate, reads with a timeout,
// whole writes. Used by the NAV200 and LMS291 drivers; works the same on a pseudo-terminal.
#pragma once

#include <nav_drivers/byte_port.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace nav_drivers {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens `path` raw, 8N1, no flow control, at `baud` (9600, 19200, 38400, 57600, 115200,
  /// 230400, 500000). Throws std::runtime_error naming the path and the reason.
  void open(const std::string& path, int baud);
  /// Changes the line speed of the open port (the LMS291's baud switch).
  void setBaud(int baud);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  /// Up to `max` bytes that arrive within timeout_ms. An empty result is a timeout; a
  /// vanished port (read error or end of file) closes the port and returns empty.
  std::vector<uint8_t> read(size_t max, int timeout_ms);
  /// Writes all bytes; false (and the port closed) when the port is gone.
  bool write(const std::vector<uint8_t>& bytes);
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::string path_;
};

/// A SerialPort at a fixed path and baud rate as a session's BytePort.
class SerialLink final : public BytePort {
 public:
  SerialLink(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}
  void open() override { port_.open(path_, baud_); }
  void close() override { port_.close(); }
  bool isOpen() const override { return port_.isOpen(); }
  std::vector<uint8_t> read(size_t max, int timeout_ms) override {
    return port_.read(max, timeout_ms);
  }
  bool write(const std::vector<uint8_t>& bytes) override { return port_.write(bytes); }
  std::string name() const override { return path_; }

 private:
  std::string path_;
  int baud_;
  SerialPort port_;
};

}  // namespace nav_drivers
