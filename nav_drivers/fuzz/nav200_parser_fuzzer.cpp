// libFuzzer target: arbitrary bytes, in arbitrary pieces, through the NAV200 parser and
// decoders. Checks, beyond "no crash, no hang, no out-of-bounds read" (ASan): every
// telegram the parser returns re-encodes to a telegram it parses back unchanged.
#include <nav_drivers/nav200_protocol.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace nav_drivers::nav200;
  Parser parser;
  size_t pos = 0;
  while (pos < size) {
    const size_t piece = 1 + (data[pos] % 64);  // the first byte of each piece sets its size
    const size_t n = piece < size - pos ? piece : size - pos;
    for (const Telegram& t : parser.feed(data + pos, n)) {
      decodePosition(t);
      if (const auto e = decodeError(t)) describe(*e);
      const auto bytes = encode(t);
      Parser again;
      const auto back = again.feed(bytes.data(), bytes.size());
      if (back.size() != 1 || back[0].data != t.data || back[0].mode != t.mode ||
          back[0].function != t.function) {
        std::abort();
      }
    }
    pos += n;
  }
  if (parser.buffered() > kMaxTelegram) std::abort();  // bounded, whatever came in
  return 0;
}
