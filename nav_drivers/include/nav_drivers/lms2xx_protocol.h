// SICK LMS2xx (LMS291) serial protocol (ROS-free): telegrams with SICK's CRC-16, the
// requests the driver needs, scan replies, and an incremental parser that resynchronises
// after garbage.
//
// Telegram: STX (0x02) | ADR | LEN (uint16 LE: bytes of CMD + data) | CMD | data |
// CRC (uint16 LE) over everything before it. ADR is 0x00 from the host, 0x80 from the
// sensor. The CRC is the LMS2xx manual's: for each byte, shift the register left by one
// (XOR 0x8005 when bit 15 was set), then XOR the last two bytes (new | previous << 8).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace nav_drivers::lms2xx {

constexpr uint8_t kStx = 0x02;
constexpr uint8_t kAddressHost = 0x00;    ///< telegrams to the sensor
constexpr uint8_t kAddressSensor = 0x80;  ///< telegrams from the sensor
constexpr size_t kMaxPayload = 812;       ///< CMD + data of the largest LMS2xx telegram
constexpr uint8_t kCmdChangeMode = 0x20;
constexpr uint8_t kModeContinuous = 0x24;  ///< continuous output of all measured values
constexpr uint8_t kMode38400 = 0x40;
constexpr uint8_t kMode19200 = 0x41;
constexpr uint8_t kMode9600 = 0x42;
constexpr uint8_t kMode500k = 0x48;
constexpr uint8_t kReplyChangeMode = 0xA0;
constexpr uint8_t kReplyScan = 0xB0;

struct Telegram {
  uint8_t address = kAddressHost;
  uint8_t command = 0;
  std::vector<uint8_t> data;
};

uint16_t crc16(const uint8_t* bytes, size_t n);
/// Throws std::length_error when CMD + data exceed kMaxPayload.
std::vector<uint8_t> encode(const Telegram& t);

Telegram changeModeRequest(uint8_t mode);  ///< 0x20 mode (baud rates, continuous output)
/// The mode byte for a baud rate (9600, 19200, 38400, 500000); nullopt for others.
std::optional<uint8_t> baudModeByte(int baud);

struct Scan {
  std::vector<double> range_m;  ///< +inf: no valid return (the sensor's codes >= 8183 mm)
  bool millimetres = true;      ///< unit flag of the reply (else centimetres)
  uint8_t status = 0;           ///< status byte at the end of the reply
};
/// A 0xB0 reply: uint16 LE info (bits 0-9 count, bits 14-15 unit: 0 cm, 1 mm), count
/// uint16 LE values (bits 0-12 the range), one status byte. nullopt when sizes disagree.
std::optional<Scan> decodeScan(const Telegram& t);
/// Encodes a 0xB0 reply in millimetres (the emulator's side); +inf/NaN -> 8191.
Telegram scanReply(const std::vector<double>& range_m, uint8_t status = 0x10);

class Parser {
 public:
  /// Whole telegrams found in the bytes fed so far; a lone ACK (0x06) or NAK (0x15) byte
  /// between telegrams is counted, anything else that cannot start a telegram is skipped
  /// one byte at a time (so the parser resynchronises after garbage).
  std::vector<Telegram> feed(const uint8_t* bytes, size_t n);
  long skippedBytes() const { return skipped_; }
  long badChecksums() const { return bad_crc_; }
  long acks() const { return acks_; }
  long naks() const { return naks_; }

 private:
  std::vector<uint8_t> buffer_;
  long skipped_ = 0, bad_crc_ = 0, acks_ = 0, naks_ = 0;
};

}  // namespace nav_drivers::lms2xx
