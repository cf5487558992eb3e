// libFuzzer target: arbitrary bytes as a NAV350's answer to the landmark request, through
// what the driver does with it: Nav350Session (decode, mm -> m, mdeg -> rad plus the
// mount's angle offset, wrapped; the device's ids) and toReflectorScan to the
// /nav200/reflectors message. The first byte picks the options (angle offset, device ids).
// Checks, beyond "no crash, no hang, no sanitizer report": the session never throws; a
// scan it returns has equal lengths, ranges finite and > 0 (at most 2^60 mm), bearings in
// [0, 2 pi), ids >= -1 (and -1 without device ids); the message carries exactly those
// values as float32 with every bearing in [0, 2 pi) (SPEC) and the stamp it was given.
#include <nav_drivers/nav350_session.h>
#include <nav_drivers/ros/conversions.h>
#include <nav_world/common.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

/// The device: a proper answer to the state change, the fuzzer's bytes to anything else.
class FuzzPort final : public nav_drivers::BytePort {
 public:
  FuzzPort(const uint8_t* data, size_t size) : answer_(data, data + size) {}
  void open() override { open_ = true; }
  void close() override { open_ = false; }
  bool isOpen() const override { return open_; }
  std::vector<uint8_t> read(size_t max, int /*timeout_ms*/) override {
    const size_t n = std::min(max, pending_.size());
    std::vector<uint8_t> out(pending_.begin(), pending_.begin() + static_cast<long>(n));
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(n));
    return out;
  }
  bool write(const std::vector<uint8_t>& bytes) override {
    const std::string request(bytes.begin(), bytes.end());
    const std::string state = "\x02sAN mNEVAChangeState 0 3\x03";
    if (request.find("mNEVAChangeState") != std::string::npos) {
      pending_.insert(pending_.end(), state.begin(), state.end());
    } else {
      pending_.insert(pending_.end(), answer_.begin(), answer_.end());
    }
    return true;
  }
  std::string name() const override { return "fuzz"; }

 private:
  std::vector<uint8_t> answer_, pending_;
  bool open_ = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  nav_drivers::Nav350SessionOptions options;
  options.angle_offset_rad = (static_cast<double>(data[0] & 0x7F) - 64.0) * 0.1;  // +-6.4 rad
  options.use_device_ids = (data[0] & 0x80) != 0;
  options.reply_timeout_s = 1e-4;
  FuzzPort port(data + 1, size - 1);
  nav_drivers::Nav350Session session(port, options);
  if (!session.connect()) return 0;  // answered, but a 100 us timeout can lapse on a busy core
  const auto scan = session.requestLandmarks();
  if (!scan) return 0;
  const size_t n = scan->range_m.size();
  if (scan->bearing_rad.size() != n || scan->id.size() != n) std::abort();
  for (size_t i = 0; i < n; ++i) {
    const double r = scan->range_m[i], b = scan->bearing_rad[i];
    if (!std::isfinite(r) || r <= 0.0 || r > 1.2e15) std::abort();
    if (!(b >= 0.0 && b < nav_world::kTwoPi)) std::abort();
    if (scan->id[i] < -1 || (!options.use_device_ids && scan->id[i] != -1)) std::abort();
  }
  const ros::Time stamp(12.5);
  const auto msg = nav_drivers::toReflectorScan(scan->range_m, scan->bearing_rad, scan->id, stamp,
                                                0.125, "nav200_link");
  if (msg.range.size() != n || msg.bearing.size() != n || msg.id != scan->id) std::abort();
  if (msg.header.stamp != stamp || msg.header.frame_id != "nav200_link") std::abort();
  for (size_t i = 0; i < n; ++i) {
    if (msg.range[i] != static_cast<float>(scan->range_m[i])) std::abort();
    const double b = msg.bearing[i];
    if (!(b >= 0.0 && b < nav_world::kTwoPi)) std::abort();
    // The float32 bearing is the double one, or 0 for one that rounds up to 2 pi.
    if (msg.bearing[i] != static_cast<float>(scan->bearing_rad[i]) && msg.bearing[i] != 0.0F) {
      std::abort();
    }
  }
  return 0;
}
