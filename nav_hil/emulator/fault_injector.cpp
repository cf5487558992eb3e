// sick_emulator's fault injection (see fault_injector.h for what each fault does).
#include "fault_injector.h"

#include <cstdio>

namespace nav_hil::emulator {

std::vector<uint8_t> FaultInjector::apply(std::vector<uint8_t> bytes, size_t checksum_bytes) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<uint8_t> out;
  if (u(rng_) < o_.noise) {
    const int n = std::uniform_int_distribution<int>(1, 40)(rng_);
    for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(rng_()));
    ++noise_;
  }
  // A byte after the first (the start byte stays, so the parser sees a damaged telegram).
  if (bytes.size() > 1 && u(rng_) < o_.corrupt) {
    bytes[std::uniform_int_distribution<size_t>(1, bytes.size() - 1)(rng_)] ^= 0x5A;
    ++corrupted_;
  }
  if (bytes.size() > checksum_bytes && u(rng_) < o_.bad_checksum) {
    bytes.back() ^= 0xFF;
    ++bad_checksums_;
  }
  if (bytes.size() > 2 && u(rng_) < o_.truncate) {
    bytes.resize(std::uniform_int_distribution<size_t>(1, bytes.size() - 1)(rng_));
    ++truncated_;
  }
  out.insert(out.end(), bytes.begin(), bytes.end());
  return out;
}

void FaultInjector::report() const {
  std::printf(
      "sick_emulator: faults injected: %ld noise bursts, %ld corrupted, %ld bad "
      "checksums, %ld truncated\n",
      noise_, corrupted_, bad_checksums_, truncated_);
}

}  // namespace nav_hil::emulator
