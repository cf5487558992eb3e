// SICK NAV200 serial protocol (ROS-free): telegrams, their encoding, and an incremental
// parser that resynchronises after garbage.
//
// Telegram: STX (0x02) | LEN (total length, STX to BCC) | MODE | FUNC | data | BCC, where
// BCC is the XOR of all preceding bytes. Integers are little-endian. MODE is an ASCII
// letter: 'S' standby, 'P' positioning, 'D' download (reflector table), 'U' upload,
// 'M' mapping; FUNC 'E' is an error telegram. A position reply ('P','P') carries x, y
// (int32 mm), heading (int16, 32768 = pi, counter-clockwise), quality (0..100, or the
// invalid flags 0xFE, 0xFF) and the number of reflectors used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nav_drivers::nav200 {

constexpr uint8_t kStx = 0x02;
constexpr size_t kMinTelegram = 5;            ///< STX LEN MODE FUNC BCC
constexpr size_t kMaxTelegram = 255;          ///< LEN is one byte
constexpr uint8_t kQualityNoPosition = 0xFE;  ///< no position (too few reflectors)
constexpr uint8_t kQualityInvalid = 0xFF;     ///< position invalid

struct Telegram {
  char mode = 0;
  char function = 0;
  std::vector<uint8_t> data;
};

/// XOR of the bytes: the BCC of a telegram is the XOR of all bytes before it.
uint8_t bcc(const uint8_t* bytes, size_t n);
/// The bytes of a telegram; throws std::length_error when the data does not fit in 250 bytes.
std::vector<uint8_t> encode(const Telegram& t);

// ---- requests the driver sends ------------------------------------------------------
Telegram standbyRequest();          ///< 'S','A'
Telegram positioningModeRequest();  ///< 'P','A'
Telegram positionRequest();         ///< 'P','P'
/// 'P','v': position with the current speed (mm/s in the sensor's map frame), which the
/// NAV200 uses to compensate its head's rotation. Speeds saturate at int16.
Telegram positionWithSpeedRequest(double vx_mps, double vy_mps);
Telegram downloadModeRequest();  ///< 'D','A'
/// 'D','R': reflector `number` of `layer` at (x, y) metres, sent as int32 mm.
Telegram downloadReflectorRequest(uint8_t layer, uint8_t number, double x_m, double y_m);

// ---- replies the driver reads -------------------------------------------------------
struct Position {
  double x_m = 0.0, y_m = 0.0;  ///< the sensor in the reflector map, metres
  double heading_rad = 0.0;     ///< in [-pi, pi)
  int quality = 0;              ///< 0..100; kQualityNoPosition / kQualityInvalid
  int reflectors = 0;           ///< reflectors used
  bool valid() const { return quality <= 100 && reflectors >= 3; }
};
/// A 'P','P' reply (12 data bytes); nullopt for any other telegram or size.
std::optional<Position> decodePosition(const Telegram& t);
/// Encodes a position reply (the emulator's side).
Telegram positionReply(const Position& p);

struct Error {
  char last_command = 0;  ///< F0: the function letter the error refers to
  int error_class = 0;    ///< F1
  int group = 0;          ///< F2
  int code = 0;           ///< F3
};
/// An error telegram (FUNC 'E', four data bytes); nullopt otherwise.
std::optional<Error> decodeError(const Telegram& t);
Telegram errorReply(char mode, const Error& e);
/// "positioning mode: reflector not available (class: spurious measurement, after 'P')".
std::string describe(const Error& e);

/// Byte-stream parser: feed it whatever the port delivers, in any pieces; it returns the
/// whole telegrams it found. Bytes that cannot start a valid telegram (wrong STX, a length
/// below 5, a bad BCC, a mode that is not a capital letter) are skipped one at a time
/// (counted), so the parser finds the next telegram after any garbage.
class Parser {
 public:
  std::vector<Telegram> feed(const uint8_t* bytes, size_t n);
  long skippedBytes() const { return skipped_; }
  long badChecksums() const { return bad_bcc_; }
  size_t buffered() const { return buffer_.size(); }

 private:
  std::vector<uint8_t> buffer_;
  long skipped_ = 0;
  long bad_bcc_ = 0;
};

}  // namespace nav_drivers::nav200
