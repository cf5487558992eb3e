// sick_emulator's fault injection: noise bursts, flipped bytes, broken checksums and cut
// telegrams, each with its probability per reply telegram (--noise, --corrupt,
// --bad-checksum, --truncate; seeded by --seed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "emulator_options.h"

namespace nav_hil::emulator {

/// Applies the configured faults to one telegram's bytes.
class FaultInjector {
 public:
  explicit FaultInjector(const Options& o) : o_(o), rng_(o.seed) {}
  /// The bytes to send for `bytes` (one encoded telegram whose last `checksum_bytes` are
  /// its checksum), each fault drawn in this order: a burst of 1..40 random bytes sent
  /// before it (noise), one byte other than the first XORed with 0x5A (corrupt), the last
  /// byte inverted (bad checksum), the telegram cut to 1..size-1 bytes (truncate).
  std::vector<uint8_t> apply(std::vector<uint8_t> bytes, size_t checksum_bytes);
  /// Prints the counts of each fault injected so far.
  void report() const;

 private:
  Options o_;
  std::mt19937 rng_;
  long noise_ = 0, corrupted_ = 0, bad_checksums_ = 0, truncated_ = 0;
};

}  // namespace nav_hil::emulator
