#include "nav_drivers/lms2xx_protocol.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace nav_drivers::lms2xx {
namespace {

constexpr uint8_t kAck = 0x06;
constexpr uint8_t kNak = 0x15;
constexpr uint16_t kInvalidMm = 8183;  ///< this and above: the sensor's error codes

uint16_t get16(const uint8_t* b) { return static_cast<uint16_t>(b[0] | (b[1] << 8)); }

void put16(std::vector<uint8_t>* out, uint16_t v) {
  out->push_back(static_cast<uint8_t>(v & 0xff));
  out->push_back(static_cast<uint8_t>(v >> 8));
}

bool isAddress(uint8_t a) { return a == kAddressHost || (a & 0x80) != 0; }

}  // namespace

uint16_t crc16(const uint8_t* bytes, size_t n) {
  uint16_t crc = 0;
  uint8_t previous = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t current = bytes[i];
    crc = (crc & 0x8000) ? static_cast<uint16_t>(((crc & 0x7fff) << 1) ^ 0x8005)
                         : static_cast<uint16_t>(crc << 1);
    crc ^= static_cast<uint16_t>(current | (previous << 8));
    previous = current;
  }
  return crc;
}

std::vector<uint8_t> encode(const Telegram& t) {
  const size_t payload = 1 + t.data.size();
  if (payload > kMaxPayload) throw std::length_error("LMS2xx telegram longer than 812 bytes");
  std::vector<uint8_t> out{kStx, t.address};
  put16(&out, static_cast<uint16_t>(payload));
  out.push_back(t.command);
  out.insert(out.end(), t.data.begin(), t.data.end());
  put16(&out, crc16(out.data(), out.size()));
  return out;
}

Telegram changeModeRequest(uint8_t mode) { return {kAddressHost, kCmdChangeMode, {mode}}; }

std::optional<uint8_t> baudModeByte(int baud) {
  switch (baud) {
    case 9600:
      return kMode9600;
    case 19200:
      return kMode19200;
    case 38400:
      return kMode38400;
    case 500000:
      return kMode500k;
    default:
      return std::nullopt;
  }
}

std::optional<Scan> decodeScan(const Telegram& t) {
  if (t.command != kReplyScan || t.data.size() < 3) return std::nullopt;
  const uint16_t info = get16(t.data.data());
  const size_t count = info & 0x03ff;
  if (t.data.size() != 2 + 2 * count + 1) return std::nullopt;
  Scan s;
  const unsigned unit = (info >> 14) & 0x3;
  if (unit > 1) return std::nullopt;
  s.millimetres = unit == 1;
  const double scale = s.millimetres ? 1e-3 : 1e-2;
  s.range_m.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const uint16_t v = get16(&t.data[2 + 2 * i]) & 0x1fff;
    s.range_m.push_back(v >= kInvalidMm ? std::numeric_limits<double>::infinity() : v * scale);
  }
  s.status = t.data.back();
  return s;
}

Telegram scanReply(const std::vector<double>& range_m, uint8_t status) {
  Telegram t{kAddressSensor, kReplyScan, {}};
  const size_t count = std::min<size_t>(range_m.size(), 0x03ff);
  put16(&t.data, static_cast<uint16_t>(count | (1u << 14)));
  for (size_t i = 0; i < count; ++i) {
    const double mm = range_m[i] * 1000.0;
    const uint16_t v = std::isfinite(mm) && mm >= 0.0 && mm < kInvalidMm
                           ? static_cast<uint16_t>(std::lround(mm))
                           : uint16_t{8191};
    put16(&t.data, v);
  }
  t.data.push_back(status);
  return t;
}

std::vector<Telegram> Parser::feed(const uint8_t* bytes, size_t n) {
  std::vector<Telegram> out;
  if (bytes != nullptr && n > 0) buffer_.insert(buffer_.end(), bytes, bytes + n);
  size_t pos = 0;
  while (pos < buffer_.size()) {
    const uint8_t* b = buffer_.data() + pos;
    const size_t left = buffer_.size() - pos;
    if (b[0] != kStx) {
      if (b[0] == kAck) {
        ++acks_;
      } else if (b[0] == kNak) {
        ++naks_;
      } else {
        ++skipped_;
      }
      ++pos;
      continue;
    }
    if (left < 4) break;  // header incomplete
    const size_t payload = get16(b + 2);
    if (!isAddress(b[1]) || payload == 0 || payload > kMaxPayload) {
      ++skipped_;
      ++pos;
      continue;
    }
    const size_t total = 4 + payload + 2;
    if (left < total) break;  // wait for the rest
    if (crc16(b, 4 + payload) != get16(b + 4 + payload)) {
      ++bad_crc_;
      ++skipped_;
      ++pos;
      continue;
    }
    out.push_back(Telegram{b[1], b[4], std::vector<uint8_t>(b + 5, b + 4 + payload)});
    pos += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(pos));
  return out;
}

}  // namespace nav_drivers::lms2xx
