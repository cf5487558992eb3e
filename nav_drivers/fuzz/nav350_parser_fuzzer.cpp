// libFuzzer target: arbitrary bytes, in arbitrary pieces, through the NAV350 CoLa-A
// parser and decoders. Checks, beyond "no crash, no hang, no out-of-bounds read" (ASan):
// every telegram the parser returns re-encodes to one it parses back unchanged, and a
// landmark answer it decodes re-encodes to one that decodes to the same reflectors.
#include <nav_drivers/nav350_protocol.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace nav_drivers::nav350;
  Parser parser;
  size_t pos = 0;
  while (pos < size) {
    const size_t piece = 1 + (data[pos] % 64);  // the first byte of each piece sets its size
    const size_t n = piece < size - pos ? piece : size - pos;
    for (const Tokens& t : parser.feed(data + pos, n)) {
      decodeChangeState(t);
      if (const auto code = decodeRefusal(t)) describeError(*code);
      const auto bytes = encode(t);
      Parser again;
      const auto back = again.feed(bytes.data(), bytes.size());
      if (back.size() != 1 || back[0] != t) std::abort();
      if (const auto d = decodeLandmarkData(t)) {
        const auto e = encode(landmarkDataAnswer(*d));
        Parser third;
        const auto t3 = third.feed(e.data(), e.size());
        const auto d3 = t3.size() == 1 ? decodeLandmarkData(t3[0]) : std::nullopt;
        if (!d3 || d3->reflectors.size() != d->reflectors.size()) std::abort();
        for (size_t i = 0; i < d->reflectors.size(); ++i) {
          if (d3->reflectors[i].dist_mm != d->reflectors[i].dist_mm ||
              d3->reflectors[i].phi_mdeg != d->reflectors[i].phi_mdeg ||
              d3->reflectors[i].global_id != d->reflectors[i].global_id) {
            std::abort();
          }
        }
      }
    }
    pos += n;
  }
  return 0;
}
