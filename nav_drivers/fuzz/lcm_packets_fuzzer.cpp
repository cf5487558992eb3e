// libFuzzer target: arbitrary bytes through every checked LCM decoder (the packets the
// bridge takes from the microcontroller and the ultrasonic board, and the ones the
// microcontroller's side takes from us). Checks, beyond "no crash, no hang, no sanitizer
// report, no allocation the packet asks for beyond its size" (-rss_limit_mb): at most one
// decoder accepts a packet (the fingerprints differ); what a decoder accepts keeps its
// documented ranges (duties in [-1, 1], at most kMaxSonarCount ranges, none NaN or
// negative); and re-encoding the accepted packet gives back the very bytes received, the
// time field (utime, microseconds through seconds as a double) aside.
#include <nav_drivers/lcm_packets.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

/// The bytes received and the re-encoded ones agree everywhere but the utime field
/// (bytes 8..15, right after the fingerprint, in every type).
void expectSameBytes(const uint8_t* data, size_t size, const std::vector<uint8_t>& again) {
  if (again.size() != size) std::abort();
  if (std::memcmp(data, again.data(), 8) != 0) std::abort();
  if (size > 16 && std::memcmp(data + 16, again.data() + 16, size - 16) != 0) std::abort();
}

template <class T>
const T* accepted(const std::variant<T, nav_drivers::PacketError>& r, int* count) {
  const T* v = std::get_if<T>(&r);
  if (v != nullptr) ++*count;
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace nav_drivers;
  int count = 0;
  const auto motor = decodeMotorCommand(data, size);
  if (const auto* m = accepted(motor, &count)) {
    if (!(std::abs(m->duty_left) <= 1.0 && std::abs(m->duty_right) <= 1.0)) std::abort();
    expectSameBytes(data, size, encode(toLcm(*m)));
  }
  const auto encoders = decodeEncoders(data, size);
  if (const auto* e = accepted(encoders, &count)) expectSameBytes(data, size, encode(toLcm(*e)));
  const auto sonar = decodeSonar(data, size);
  if (const auto* s = accepted(sonar, &count)) {
    if (s->range_m.size() > static_cast<size_t>(kMaxSonarCount)) std::abort();
    for (const double r : s->range_m) {
      if (std::isnan(r) || (std::isfinite(r) && r < 0.0)) std::abort();
    }
    expectSameBytes(data, size, encode(toLcm(*s)));
  }
  const auto status = decodeStatus(data, size);
  if (const auto* s = accepted(status, &count)) expectSameBytes(data, size, encode(toLcm(*s)));
  const auto wheels = decodeSimWheels(data, size);
  if (const auto* w = accepted(wheels, &count)) {
    if (!std::isfinite(w->left_mps) || !std::isfinite(w->right_mps)) std::abort();
    expectSameBytes(data, size, encode(toLcm(*w)));
  }
  if (count > 1) std::abort();
  // Every refusal has its tag.
  for (const auto* e : {std::get_if<PacketError>(&motor), std::get_if<PacketError>(&encoders),
                        std::get_if<PacketError>(&sonar), std::get_if<PacketError>(&status),
                        std::get_if<PacketError>(&wheels)}) {
    if (e != nullptr && std::strncmp(tag(*e), "LCM_", 4) != 0) std::abort();
  }
  return 0;
}
