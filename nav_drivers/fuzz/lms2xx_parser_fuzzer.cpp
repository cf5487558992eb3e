// libFuzzer target: arbitrary bytes, in arbitrary pieces, through the LMS2xx parser and
// the scan decoder; every telegram found must re-encode and parse back unchanged.
#include <nav_drivers/lms2xx_protocol.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace nav_drivers::lms2xx;
  Parser parser;
  size_t pos = 0;
  while (pos < size) {
    const size_t piece = 1 + (data[pos] % 128);
    const size_t n = piece < size - pos ? piece : size - pos;
    for (const Telegram& t : parser.feed(data + pos, n)) {
      decodeScan(t);
      const auto bytes = encode(t);
      Parser again;
      const auto back = again.feed(bytes.data(), bytes.size());
      if (back.size() != 1 || back[0].data != t.data || back[0].command != t.command ||
          back[0].address != t.address) {
        std::abort();
      }
    }
    pos += n;
  }
  return 0;
}
