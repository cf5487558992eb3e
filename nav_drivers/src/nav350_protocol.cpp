#include "nav_drivers/nav350_protocol.h"

#include <cctype>
#include <limits>
#include <stdexcept>

namespace nav_drivers::nav350 {
namespace {

/// Reads the tokens of an answer one at a time; any missing or non-numeric field makes
/// the whole answer invalid (ok() false).
class Reader {
 public:
  Reader(const Tokens& t, size_t start) : t_(t), i_(start) {}
  long long number() {
    if (!ok_ || i_ >= t_.size()) return fail();
    const auto v = parseNumber(t_[i_++]);
    return v ? *v : fail();
  }
  /// An unsigned field: in [0, max].
  long long count(long long max = 0xFFFFFFFFLL) {
    const long long v = number();
    if (v < 0 || v > max) fail();
    return v;
  }
  /// A signed 32-bit field (coordinates).
  long long signed32() {
    const long long v = number();
    if (v < -2147483648LL || v > 2147483647LL) fail();
    return v;
  }
  bool flag() {
    const long long v = number();
    if (v != 0 && v != 1) fail();
    return v == 1;
  }
  bool ok() const { return ok_; }
  size_t left() const { return ok_ && i_ <= t_.size() ? t_.size() - i_ : 0; }

 private:
  long long fail() {
    ok_ = false;
    return 0;
  }
  const Tokens& t_;
  size_t i_;
  bool ok_ = true;
};

bool isAnswer(const Tokens& t, const char* method) {
  return t.size() >= 2 && t[0] == "sAN" && t[1] == method;
}

}  // namespace

std::vector<uint8_t> encode(const Tokens& tokens) {
  std::vector<uint8_t> out{kStx};
  for (size_t i = 0; i < tokens.size(); ++i) {
    const auto& token = tokens[i];
    if (token.empty()) throw std::invalid_argument("CoLa-A: empty token");
    for (const char c : token) {
      if (c <= 0x20 || c > 0x7E)
        throw std::invalid_argument("CoLa-A: token '" + token + "' has a space or control byte");
    }
    if (i > 0) out.push_back(' ');
    out.insert(out.end(), token.begin(), token.end());
  }
  out.push_back(kEtx);
  return out;
}

std::optional<long long> parseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  if (s[0] == '+' || s[0] == '-') {
    if (s.size() == 1 || s.size() > 20) return std::nullopt;
    long long v = 0;
    for (size_t i = 1; i < s.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
      const int d = s[i] - '0';
      if (v > (std::numeric_limits<long long>::max() - d) / 10) return std::nullopt;
      v = v * 10 + d;
    }
    return s[0] == '-' ? -v : v;
  }
  if (s.size() > 15) return std::nullopt;  // 60 bits at most: no overflow below
  long long v = 0;
  for (const char c : s) {
    int d = 0;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else
      return std::nullopt;
    v = v * 16 + d;
  }
  return v;
}

std::string hex(unsigned long long v) {
  static const char kDigits[] = "0123456789ABCDEF";
  std::string s;
  do {
    s.insert(s.begin(), kDigits[v % 16]);
    v /= 16;
  } while (v > 0);
  return s;
}

std::string decimal(long long v) { return (v < 0 ? "-" : "+") + std::to_string(v < 0 ? -v : v); }

Tokens changeStateRequest(int state) {
  return {"sMN", "mNEVAChangeState", hex(static_cast<unsigned>(state))};
}

Tokens landmarkDataRequest(bool wait_for_next, int mask) {
  return {"sMN", "mNLMDGetData", wait_for_next ? "1" : "0", hex(static_cast<unsigned>(mask))};
}

std::optional<ChangeStateAnswer> decodeChangeState(const Tokens& t) {
  if (!isAnswer(t, "mNEVAChangeState") || t.size() != 4) return std::nullopt;
  Reader r(t, 2);
  ChangeStateAnswer a{static_cast<int>(r.count(0xFFFF)), static_cast<int>(r.count(0xFF))};
  if (!r.ok()) return std::nullopt;
  return a;
}

Tokens changeStateAnswer(const ChangeStateAnswer& a) {
  return {"sAN", "mNEVAChangeState", hex(static_cast<unsigned>(a.error)),
          hex(static_cast<unsigned>(a.state))};
}

std::optional<LandmarkData> decodeLandmarkData(const Tokens& t) {
  if (!isAnswer(t, "mNLMDGetData")) return std::nullopt;
  Reader r(t, 2);
  LandmarkData d;
  d.version = static_cast<int>(r.count(0xFFFF));
  d.error = static_cast<int>(r.count(0xFFFF));
  d.wait = static_cast<int>(r.count(0xFF));
  d.mask = static_cast<int>(r.count(0xFF));
  if (r.flag()) {
    d.filter = static_cast<int>(r.count(0xFF));
    const long long n = r.count(0xFFFF);
    // Each reflector takes at least 3 tokens: a count beyond what follows is a lie.
    if (!r.ok() || n < 0 || static_cast<unsigned long long>(n) * 3 > r.left()) return std::nullopt;
    for (long long k = 0; k < n && r.ok(); ++k) {
      Reflector f;
      f.has_cartesian = r.flag();
      if (f.has_cartesian) {
        f.x_mm = r.signed32();
        f.y_mm = r.signed32();
      }
      f.has_polar = r.flag();
      if (f.has_polar) {
        f.dist_mm = r.count();
        f.phi_mdeg = r.count(360000);
      }
      f.has_optional = r.flag();
      if (f.has_optional) {
        for (long long* field :
             {&f.local_id, &f.global_id, &f.type, &f.subtype, &f.quality, &f.timestamp_ms,
              &f.size_mm, &f.hit_count, &f.mean_echo, &f.start_index, &f.end_index}) {
          *field = r.count();
        }
      }
      d.reflectors.push_back(f);
    }
  }
  r.flag();  // scan data follow (its content, if any, is not used)
  if (!r.ok()) return std::nullopt;
  return d;
}

Tokens landmarkDataAnswer(const LandmarkData& d) {
  const auto u = [](long long v) { return hex(static_cast<unsigned long long>(v)); };
  Tokens t{"sAN",      "mNLMDGetData", u(d.version),
           u(d.error), u(d.wait),      u(d.mask),
           "1",        u(d.filter),    u(static_cast<long long>(d.reflectors.size()))};
  for (const auto& f : d.reflectors) {
    t.push_back(f.has_cartesian ? "1" : "0");
    if (f.has_cartesian) {
      t.push_back(decimal(f.x_mm));
      t.push_back(decimal(f.y_mm));
    }
    t.push_back(f.has_polar ? "1" : "0");
    if (f.has_polar) {
      t.push_back(u(f.dist_mm));
      t.push_back(u(f.phi_mdeg));
    }
    t.push_back(f.has_optional ? "1" : "0");
    if (f.has_optional) {
      for (const long long v :
           {f.local_id, f.global_id, f.type, f.subtype, f.quality, f.timestamp_ms, f.size_mm,
            f.hit_count, f.mean_echo, f.start_index, f.end_index}) {
        t.push_back(u(v));
      }
    }
  }
  t.push_back("0");  // no scan data
  return t;
}

std::optional<int> decodeRefusal(const Tokens& t) {
  if (t.size() != 2 || t[0] != "sFA") return std::nullopt;
  const auto v = parseNumber(t[1]);
  if (!v || *v < 0 || *v > 0xFFFF) return std::nullopt;
  return static_cast<int>(*v);
}

std::string describeError(int code) {
  static const char* const kNames[] = {
      "Sopas_Ok: no error",
      "Sopas_Error_METHODIN_ACCESSDENIED: method not allowed at this access level",
      "Sopas_Error_METHODIN_UNKNOWNINDEX: unknown method",
      "Sopas_Error_VARIABLE_UNKNOWNINDEX: unknown variable",
      "Sopas_Error_LOCALCONDITIONFAILED: not possible in the current state (operating mode?)",
      "Sopas_Error_INVALID_DATA: invalid data",
      "Sopas_Error_UNKNOWN_ERROR: unknown error",
      "Sopas_Error_BUFFER_OVERFLOW: buffer overflow",
      "Sopas_Error_BUFFER_UNDERFLOW: buffer underflow",
      "Sopas_Error_ERROR_UNKNOWN_TYPE: unknown type",
      "Sopas_Error_VARIABLE_WRITE_ACCESSDENIED: variable not writable at this access level",
      "Sopas_Error_UNKNOWN_CMD_FOR_NAMESERVER: unknown command for the name server",
      "Sopas_Error_UNKNOWN_COLA_COMMAND: unknown CoLa command",
      "Sopas_Error_METHODIN_SERVER_BUSY: device busy",
      "Sopas_Error_FLEX_OUT_OF_BOUNDS: array index out of bounds",
      "Sopas_Error_EVENTREG_UNKNOWNINDEX: unknown event",
      "Sopas_Error_COLA_A_VALUE_OVERFLOW: CoLa-A value overflow",
      "Sopas_Error_COLA_A_INVALID_CHARACTER: invalid character in the telegram",
  };
  const std::string text = code >= 0 && code < static_cast<int>(std::size(kNames))
                               ? kNames[code]
                               : "device error not in the CoLa list";
  return text + " (" + std::to_string(code) + ")";
}

void Parser::drop() {
  skipped_ += static_cast<long>(buffer_.size()) + 1;  // and its STX
  ++dropped_;
  buffer_.clear();
  inside_ = false;
}

std::vector<Tokens> Parser::feed(const uint8_t* bytes, size_t n) {
  std::vector<Tokens> out;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t b = bytes[i];
    if (!inside_) {
      if (b == kStx) {
        inside_ = true;
        buffer_.clear();
      } else {
        ++skipped_;
      }
      continue;
    }
    if (b == kStx) {  // the last one was cut short: start over with this one
      drop();
      inside_ = true;
      continue;
    }
    if (b == kEtx) {
      Tokens t;
      std::string token;
      for (const char c : buffer_) {
        if (c == ' ') {
          if (!token.empty()) t.push_back(std::move(token));
          token.clear();
        } else {
          token.push_back(c);
        }
      }
      if (!token.empty()) t.push_back(std::move(token));
      buffer_.clear();
      inside_ = false;
      if (t.empty()) {
        ++dropped_;
        skipped_ += 2;
      } else {
        out.push_back(std::move(t));
      }
      continue;
    }
    if (b < 0x20 || b > 0x7E || buffer_.size() >= kMaxTelegram) {
      drop();
      ++skipped_;  // this byte too
      continue;
    }
    buffer_.push_back(static_cast<char>(b));
  }
  return out;
}

}  // namespace nav_drivers::nav350
