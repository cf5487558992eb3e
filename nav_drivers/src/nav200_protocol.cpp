#include "nav_drivers/nav200_protocol.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nav_world/common.h>

namespace nav_drivers::nav200 {
namespace {

using nav_world::kPi;

void putInt(std::vector<uint8_t>* out, int64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<uint8_t>((v >> (8 * i)) & 0xff));
}

int32_t getInt32(const uint8_t* b) {
  return static_cast<int32_t>(static_cast<uint32_t>(b[0]) | (static_cast<uint32_t>(b[1]) << 8) |
                              (static_cast<uint32_t>(b[2]) << 16) |
                              (static_cast<uint32_t>(b[3]) << 24));
}

int16_t getInt16(const uint8_t* b) {
  return static_cast<int16_t>(static_cast<uint16_t>(b[0] | (b[1] << 8)));
}

int16_t saturate16(double v) {
  return static_cast<int16_t>(std::clamp(std::round(v), -32768.0, 32767.0));
}

int32_t millimetres(double m) {
  return static_cast<int32_t>(std::clamp(std::round(m * 1000.0), -2147483648.0, 2147483647.0));
}

bool isModeLetter(uint8_t c) { return c >= 'A' && c <= 'Z'; }

}  // namespace

uint8_t bcc(const uint8_t* bytes, size_t n) {
  uint8_t x = 0;
  for (size_t i = 0; i < n; ++i) x ^= bytes[i];
  return x;
}

std::vector<uint8_t> encode(const Telegram& t) {
  if (t.data.size() > kMaxTelegram - kMinTelegram) {
    throw std::length_error("NAV200 telegram data longer than 250 bytes");
  }
  std::vector<uint8_t> out;
  out.reserve(t.data.size() + kMinTelegram);
  out.push_back(kStx);
  out.push_back(static_cast<uint8_t>(t.data.size() + kMinTelegram));
  out.push_back(static_cast<uint8_t>(t.mode));
  out.push_back(static_cast<uint8_t>(t.function));
  out.insert(out.end(), t.data.begin(), t.data.end());
  out.push_back(bcc(out.data(), out.size()));
  return out;
}

Telegram standbyRequest() { return {'S', 'A', {}}; }
Telegram positioningModeRequest() { return {'P', 'A', {}}; }
Telegram positionRequest() { return {'P', 'P', {}}; }
Telegram downloadModeRequest() { return {'D', 'A', {}}; }

Telegram positionWithSpeedRequest(double vx_mps, double vy_mps) {
  Telegram t{'P', 'v', {}};
  putInt(&t.data, saturate16(vx_mps * 1000.0), 2);
  putInt(&t.data, saturate16(vy_mps * 1000.0), 2);
  return t;
}

Telegram downloadReflectorRequest(uint8_t layer, uint8_t number, double x_m, double y_m) {
  Telegram t{'D', 'R', {layer, number}};
  putInt(&t.data, millimetres(x_m), 4);
  putInt(&t.data, millimetres(y_m), 4);
  return t;
}

std::optional<Position> decodePosition(const Telegram& t) {
  if (t.mode != 'P' || t.function != 'P' || t.data.size() != 12) return std::nullopt;
  Position p;
  p.x_m = getInt32(&t.data[0]) * 1e-3;
  p.y_m = getInt32(&t.data[4]) * 1e-3;
  p.heading_rad = getInt16(&t.data[8]) * (kPi / 32768.0);
  p.quality = t.data[10];
  p.reflectors = t.data[11];
  return p;
}

Telegram positionReply(const Position& p) {
  Telegram t{'P', 'P', {}};
  putInt(&t.data, millimetres(p.x_m), 4);
  putInt(&t.data, millimetres(p.y_m), 4);
  // heading: wrap to [-pi, pi) first, then 32768 counts per pi
  double h = std::fmod(p.heading_rad + kPi, 2.0 * kPi);
  if (h < 0.0) h += 2.0 * kPi;
  putInt(&t.data, saturate16((h - kPi) * 32768.0 / kPi), 2);
  t.data.push_back(static_cast<uint8_t>(std::clamp(p.quality, 0, 255)));
  t.data.push_back(static_cast<uint8_t>(std::clamp(p.reflectors, 0, 255)));
  return t;
}

std::optional<Error> decodeError(const Telegram& t) {
  if (t.function != 'E' || t.data.size() != 4) return std::nullopt;
  return Error{static_cast<char>(t.data[0]), t.data[1], t.data[2], t.data[3]};
}

Telegram errorReply(char mode, const Error& e) {
  return {mode,
          'E',
          {static_cast<uint8_t>(e.last_command), static_cast<uint8_t>(e.error_class),
           static_cast<uint8_t>(e.group), static_cast<uint8_t>(e.code)}};
}

std::string describe(const Error& e) {
  static const char* const kClasses[] = {"?",
                                         "user software",
                                         "transputer",
                                         "connection between TPU and sensor",
                                         "spurious measurement",
                                         "spurious angular measurement",
                                         "connection to reflector memory",
                                         "RS-232 connection between user computer and TPU"};
  static const char* const kGroups[] = {"?",
                                        "input/output, telegram traffic",
                                        "standby mode",
                                        "handling reference reflectors",
                                        "download mode",
                                        "upload mode",
                                        "mapping mode",
                                        "positioning mode",
                                        "test mode",
                                        "navigation, general"};
  static const char* const kCodes[] = {"?",
                                       "unknown command",
                                       "command not implemented",
                                       "wrong command",
                                       "reflector not available",
                                       "wrong reflector number",
                                       "wrong data block",
                                       "input not possible",
                                       "invalid layer",
                                       "no reflectors in layer",
                                       "all reflectors transferred",
                                       "communication error",
                                       "error initialising the reference reflectors",
                                       "wrong radii for the effective range",
                                       "flash EPROM not functional",
                                       "wrong reflector radius"};
  auto pick = [](const char* const* table, size_t n, int i) -> std::string {
    return i >= 0 && static_cast<size_t>(i) < n ? table[i] : "unknown (" + std::to_string(i) + ")";
  };
  std::string last =
      e.last_command >= 32 && e.last_command < 127
          ? std::string("'") + e.last_command + "'"
          : std::to_string(static_cast<int>(static_cast<unsigned char>(e.last_command)));
  return pick(kGroups, std::size(kGroups), e.group) + ": " +
         pick(kCodes, std::size(kCodes), e.code) +
         " (class: " + pick(kClasses, std::size(kClasses), e.error_class) + ", after " + last + ")";
}

std::vector<Telegram> Parser::feed(const uint8_t* bytes, size_t n) {
  std::vector<Telegram> out;
  if (bytes != nullptr && n > 0) buffer_.insert(buffer_.end(), bytes, bytes + n);
  size_t pos = 0;
  // (1) Find STX with a plausible header, (2) wait for the whole telegram, (3) check the
  // BCC; on any failure skip one byte and search again.
  while (buffer_.size() - pos >= 2) {
    const uint8_t* b = buffer_.data() + pos;
    const size_t len = b[1];
    if (b[0] != kStx || len < kMinTelegram) {
      ++pos;
      ++skipped_;
      continue;
    }
    if (buffer_.size() - pos >= 3 && !isModeLetter(b[2])) {
      ++pos;
      ++skipped_;
      continue;
    }
    if (buffer_.size() - pos < len) break;  // incomplete: wait for more bytes
    if (bcc(b, len - 1) != b[len - 1]) {
      ++bad_bcc_;
      ++pos;
      ++skipped_;
      continue;
    }
    out.push_back(Telegram{static_cast<char>(b[2]), static_cast<char>(b[3]),
                           std::vector<uint8_t>(b + 4, b + len - 1)});
    pos += len;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(pos));
  return out;
}

}  // namespace nav_drivers::nav200
