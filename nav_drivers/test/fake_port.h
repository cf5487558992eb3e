// A BytePort for the session tests: whatever the session writes goes to `device`, a
// function that returns the bytes the device sends back (queued for read()). The port can
// refuse to open, vanish, and deliver the reply in pieces.
#pragma once

#include <nav_drivers/byte_port.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace nav_drivers::testing {

class FakePort final : public BytePort {
 public:
  using Bytes = std::vector<uint8_t>;
  std::function<Bytes(const Bytes&)> device;
  bool refuse_open = false;  ///< open() throws, as for a missing device
  size_t piece = 0;          ///< > 0: read() returns at most this many bytes
  int opens = 0;
  std::vector<Bytes> written;  ///< every write, in order

  void open() override {
    ++opens;
    if (refuse_open) throw std::runtime_error("/dev/fake: No such file or directory");
    open_ = true;
    pending_.clear();
  }
  void close() override { open_ = false; }
  bool isOpen() const override { return open_; }
  /// The device is unplugged: the port closes, as SerialPort does on a read error.
  void vanish() { open_ = false; }
  std::vector<uint8_t> read(size_t max, int timeout_ms) override {
    if (!open_) return {};
    if (pending_.empty()) {
      // Nothing to read: a timeout, shortened (the sessions' waits are bounded by time).
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 2)));
      return {};
    }
    size_t n = std::min(max, pending_.size());
    if (piece > 0) n = std::min(n, piece);
    Bytes out(pending_.begin(), pending_.begin() + static_cast<long>(n));
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(n));
    return out;
  }
  bool write(const std::vector<uint8_t>& bytes) override {
    if (!open_) return false;
    written.push_back(bytes);
    if (device) {
      const Bytes reply = device(bytes);
      pending_.insert(pending_.end(), reply.begin(), reply.end());
    }
    return true;
  }
  std::string name() const override { return "/dev/fake"; }

 private:
  bool open_ = false;
  std::deque<uint8_t> pending_;
};

}  // namespace nav_drivers::testing
