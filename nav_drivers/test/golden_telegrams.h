// Golden telegrams: bytes written out by hand from each device's published layout, with
// what every field means. The drivers' tests decode them (nav_drivers/test/*_protocol_test,
// conversions_test) and the emulators' test checks the emulators send exactly them
// (nav_hil/test/device_telegrams_test.cpp): the two sides share the codec, so a misreading
// of a layout on both would pass every round trip, but not these.
//
// Layouts:
// - NAV200: STX 0x02 | LEN (all bytes, BCC included) | MODE | FUNCTION | data, little
//   endian | BCC = XOR of every byte before it.
// - LMS2xx: STX 0x02 | address (0x00 to the sensor, 0x80 from it) | LEN, 16 bit little
//   endian, of command + data | command | data | CRC16 little endian (SICK's CRC, generator
//   0x8005 over byte pairs, as printed in the LMS2xx telegram listing). The CRCs below were
//   computed by a separate script from that listing's C function, not by the driver.
// - NAV350 CoLa-A: STX 0x02 | ASCII tokens separated by one space | ETX 0x03, no checksum;
//   unsigned numbers in hexadecimal, signed ones as sign and decimal digits. The field order
//   of a reflector follows SICK's telegram listing (the same order as the public NAV350
//   tools' reflector records: cartesian flag, x, y, polar flag, dist, phi, optional flag,
//   local id, global id, type, subtype, quality, timestamp, size, hit count, mean echo,
//   start index, end index).
#pragma once

#include <cstdint>
#include <vector>

namespace nav_drivers::golden {

using Bytes = std::vector<uint8_t>;

// ---- NAV200 ---------------------------------------------------------------------------
/// 'P','P': position request. 02 ^ 05 ^ 50 ^ 50 = 07.
inline const Bytes kNav200PositionRequest{0x02, 0x05, 'P', 'P', 0x07};
/// 'P','v': position request with the vehicle's speed, vx = 0.3 m/s (300 mm/s = 2C 01),
/// vy = -0.1 m/s (-100 = 9C FF); BCC 02^09^50^76^2C^01^9C^FF = 0x63.
inline const Bytes kNav200PositionWithSpeedRequest{0x02, 0x09, 'P',  'v', 0x2C,
                                                   0x01, 0x9C, 0xFF, 0x63};
/// 'P','P' reply: x = 1000 mm (E8 03 00 00), y = -2 mm (FE FF FF FF), heading 16384 of
/// 65536 per turn = 90 deg (00 40), quality 80 (0x50), 5 reflectors; LEN 17, BCC EC.
inline const Bytes kNav200PositionReply{0x02, 0x11, 'P',  'P',  0xE8, 0x03, 0x00, 0x00, 0xFE,
                                        0xFF, 0xFF, 0xFF, 0x00, 0x40, 0x50, 0x05, 0xEC};

// ---- LMS2xx ---------------------------------------------------------------------------
/// 0x20 0x24: change to continuous output of every scan; CRC 0x0834.
inline const Bytes kLmsContinuousRequest{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08};
/// ACK (0x06), then the 0xA0 reply: change-mode success 0x00, status 0x10; CRC 0x0A16.
inline const Bytes kLmsModeChangeReply{0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A};
/// A 0xB0 scan of 3 values: count 3 with unit bits 01 = mm (03 40), 1000 mm (E8 03), 8191
/// = no return (FF 1F), 250 mm (FA 00), status 0x10; LEN 10; CRC 0x3E09.
inline const Bytes kLmsThreeValueScan{0x02, 0x80, 0x0A, 0x00, 0xB0, 0x03, 0x40, 0xE8,
                                      0x03, 0xFF, 0x1F, 0xFA, 0x00, 0x10, 0x09, 0x3E};

// ---- NAV350 ---------------------------------------------------------------------------
/// The driver's request in landmark mode: wait for the next revolution (1), mask 0.
inline const char kNav350LandmarkRequest[] = "\x02sMN mNLMDGetData 1 0\x03";
/// An answer with two reflectors: version 0, error 0, wait 1, mask 0, landmark data follow
/// 1, filter 0, 2 reflectors;
///   1: cartesian 0, polar 1, dist 1F40 = 8000 mm, phi 15F90 = 90000 mdeg, optional 1,
///      local id 1, global id 7, type 0, subtype 0, quality 5A = 90, timestamp 3E8 =
///      1000 ms, size 50 = 80 mm, hit count C = 12, mean echo 64 = 100, start 0, end 0;
///   2: cartesian 1, x +1500 mm, y -200 mm, polar 1, dist 1388 = 5000 mm, phi 2BF20 =
///      180000 mdeg, optional 0;
/// then scan data follow 0.
inline const char kNav350LandmarkAnswer[] =
    "\x02sAN mNLMDGetData 0 0 1 0 1 0 2 "
    "0 1 1F40 15F90 1 1 7 0 0 5A 3E8 50 C 64 0 0 "
    "1 +1500 -200 1 1388 2BF20 0 "
    "0\x03";
/// What the emulator reports for one revolution that started at 2.000 s and took 0.125 s
/// (nav_hil's nav350_device): reflector 1 at 8.000 m, 90 deg, the world's id 7; reflector 2
/// at 5.000 m, 180 deg, no id. Version 0, error 0, wait 1, mask 0, landmark data 1, filter
/// 0, 2 reflectors, each polar only with the optional block: local id 1 / 2, global id 7 /
/// 0, type 0, subtype 0, quality 64 = 100, timestamp = when the head passed it, 2000 +
/// 125 * 90 / 360 = 2031.25 -> 7EF = 2031 ms / 2000 + 125 * 180 / 360 = 2062.5 -> 80F =
/// 2063 ms, size, hit count, mean echo, start and end index 0; scan data 0.
inline const char kNav350EmulatorAnswer[] =
    "\x02sAN mNLMDGetData 0 0 1 0 1 0 2 "
    "0 1 1F40 15F90 1 1 7 0 0 64 7EF 0 0 0 0 0 "
    "0 1 1388 2BF20 1 2 0 0 0 64 80F 0 0 0 0 0 "
    "0\x03";

}  // namespace nav_drivers::golden
