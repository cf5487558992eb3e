// SICK NAV350 landmark mode over its serial host interface (ROS-free): CoLa-A telegrams,
// their encoding, and an incremental parser that resynchronises after garbage. The
// NAV200 driver speaks this when `protocol: nav350_landmark`: the device reports the raw
// range and bearing of every reflector it saw in a revolution, not a position.
//
// Telegram: STX (0x02) | ASCII tokens separated by single spaces | ETX (0x03). CoLa-A
// has no checksum. Numbers are hexadecimal digits (unsigned) or a sign and decimal
// digits ("+1200", "-35"). The exchanges used:
//   sMN mNEVAChangeState <state>       ->  sAN mNEVAChangeState <error> <state>
//   sMN mNLMDGetData <wait> <mask>     ->  sAN mNLMDGetData <version> <error> <wait> <mask>
//       <landmark data follow> [<filter> <n> n x reflector] <scan data follow> ...
//   reflector: <cart> [<x mm> <y mm>] <polar> [<dist mm> <phi mdeg>] <optional>
//       [<local id> <global id> <type> <subtype> <quality> <timestamp ms> <size mm>
//        <hit count> <mean echo> <start index> <end index>]
//   a refused request                  ->  sFA <error code>
// This follows SICK's published NAV350 telegram listing as public NAV350 tools read it;
// it is checked here against our emulator only (no NAV350 on this machine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nav_drivers::nav350 {

constexpr uint8_t kStx = 0x02;
constexpr uint8_t kEtx = 0x03;
constexpr size_t kMaxTelegram = 16384;  ///< longer without ETX: dropped as garbage

constexpr int kStatePowerDown = 0;
constexpr int kStateStandby = 1;
constexpr int kStateMapping = 2;
constexpr int kStateLandmark = 3;
constexpr int kStateNavigation = 4;

using Tokens = std::vector<std::string>;

/// STX, the tokens joined by spaces, ETX. Throws std::invalid_argument for an empty or
/// non-printable token (or one with a space in it).
std::vector<uint8_t> encode(const Tokens& tokens);

/// A CoLa-A number: hex digits, or '+'/'-' and decimal digits; nullopt otherwise (also
/// on overflow of 64 bits).
std::optional<long long> parseNumber(const std::string& token);
std::string hex(unsigned long long v);  ///< "3E8"
std::string decimal(long long v);       ///< "+1000", "-35"

// ---- requests the driver sends ------------------------------------------------------
Tokens changeStateRequest(int state);
/// wait: answer with the next revolution's data (1) or the last one (0); mask 0:
/// landmarks only.
Tokens landmarkDataRequest(bool wait_for_next, int mask);

// ---- answers the driver reads -------------------------------------------------------
struct ChangeStateAnswer {
  int error = 0;
  int state = 0;
};
std::optional<ChangeStateAnswer> decodeChangeState(const Tokens& t);
Tokens changeStateAnswer(const ChangeStateAnswer& a);

struct Reflector {
  bool has_cartesian = false;
  long long x_mm = 0, y_mm = 0;
  bool has_polar = false;
  long long dist_mm = 0;   ///< from the sensor
  long long phi_mdeg = 0;  ///< bearing in the sensor frame, 1/1000 deg, 0 .. 360000
  bool has_optional = false;
  long long local_id = 0, global_id = 0, type = 0, subtype = 0, quality = 0;
  long long timestamp_ms = 0, size_mm = 0, hit_count = 0, mean_echo = 0;
  long long start_index = 0, end_index = 0;
};

struct LandmarkData {
  int version = 0;
  int error = 0;  ///< 0: data valid
  int wait = 0, mask = 0;
  int filter = 0;
  std::vector<Reflector> reflectors;
};
/// An sAN mNLMDGetData answer; nullopt when any field is missing, not a number, out of
/// its range (header fields and counts unsigned, coordinates signed 32-bit, phi within
/// 0 .. 360000), or a count does not match the tokens that follow. Scan data after the
/// landmarks is not read.
std::optional<LandmarkData> decodeLandmarkData(const Tokens& t);
/// The answer (the emulator's side), without scan data.
Tokens landmarkDataAnswer(const LandmarkData& d);

/// The code of an "sFA <code>" answer; nullopt for anything else.
std::optional<int> decodeRefusal(const Tokens& t);
/// "Sopas_Error_METHODIN_UNKNOWNINDEX (2): unknown method" and so on.
std::string describeError(int code);

/// Byte-stream parser: feed it whatever the port delivers, in any pieces; it returns the
/// whole telegrams (split into tokens). Bytes outside STX .. ETX, a telegram cut short by
/// the next STX, one with a non-printable byte, and one longer than kMaxTelegram are
/// dropped and counted, and the parser looks for the next STX.
class Parser {
 public:
  std::vector<Tokens> feed(const uint8_t* bytes, size_t n);
  long skippedBytes() const { return skipped_; }
  long droppedTelegrams() const { return dropped_; }

 private:
  void drop();
  bool inside_ = false;
  std::string buffer_;
  long skipped_ = 0;
  long dropped_ = 0;
};

}  // namespace nav_drivers::nav350
