#include "nav_drivers/recording.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace nav_drivers::recording {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RecordingError(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The fields of each data line, with its line number.
std::vector<std::pair<int, std::vector<std::string>>> records(const std::string& text) {
  std::vector<std::pair<int, std::vector<std::string>>> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream fs(line);
    while (std::getline(fs, field, ',')) {
      const auto a = field.find_first_not_of(" \t"), b = field.find_last_not_of(" \t");
      fields.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
    }
    out.emplace_back(number, std::move(fields));
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& source, int line) : where_(source + ":" + std::to_string(line)) {}
  double number(const std::string& s, const char* what, bool allow_inf = false) const {
    if (allow_inf && (s == "inf" || s == "+inf")) return std::numeric_limits<double>::infinity();
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v))
      fail(std::string(what) + " '" + s + "' is not a finite number");
    return v;
  }
  int integer(const std::string& s, const char* what, int lo, int hi) const {
    const double v = number(s, what);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(std::string(what) + " '" + s + "' is not a whole number in " + std::to_string(lo) +
           " .. " + std::to_string(hi));
    return static_cast<int>(v);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw RecordingError(where_ + ": " + what);
  }

 private:
  std::string where_;
};

void checkTime(const LineParser& p, double t, const double* previous) {
  if (previous && !(t > *previous)) p.fail("time does not increase");
}

}  // namespace

std::vector<Nav200Record> parseNav200(const std::string& text, const std::string& source) {
  std::vector<Nav200Record> out;
  for (const auto& [line, f] : records(text)) {
    const LineParser p(source, line);
    if (f.size() != 6)
      p.fail("want 6 fields (t, x_m, y_m, heading_rad, quality, reflectors), got " +
             std::to_string(f.size()));
    Nav200Record r{p.number(f[0], "t"),
                   p.number(f[1], "x_m"),
                   p.number(f[2], "y_m"),
                   p.number(f[3], "heading_rad"),
                   p.integer(f[4], "quality", 0, 255),
                   p.integer(f[5], "reflectors", 0, 32)};
    if (r.quality > 100 && r.quality != 254 && r.quality != 255)
      p.fail("quality must be 0 .. 100, or the flags 254 / 255");
    checkTime(p, r.t_s, out.empty() ? nullptr : &out.back().t_s);
    out.push_back(r);
  }
  if (out.empty()) throw RecordingError(source + ": no records");
  return out;
}

std::vector<ScanRecord> parseLms(const std::string& text, const std::string& source) {
  std::vector<ScanRecord> out;
  for (const auto& [line, f] : records(text)) {
    const LineParser p(source, line);
    if (f.size() != 182 && f.size() != 362)
      p.fail("want t and 181 or 361 ranges, got " + std::to_string(f.size()) + " fields");
    if (!out.empty() && f.size() != out.back().ranges_m.size() + 1)
      p.fail("a different number of ranges than the line before");
    ScanRecord r{p.number(f[0], "t"), {}};
    r.ranges_m.reserve(f.size() - 1);
    for (size_t i = 1; i < f.size(); ++i) {
      const double v = p.number(f[i], "range", true);
      if (v < 0.0) p.fail("range '" + f[i] + "' is negative");
      r.ranges_m.push_back(v);
    }
    checkTime(p, r.t_s, out.empty() ? nullptr : &out.back().t_s);
    out.push_back(std::move(r));
  }
  if (out.empty()) throw RecordingError(source + ": no records");
  return out;
}

std::vector<Nav200Record> loadNav200(const std::string& path) {
  return parseNav200(readFile(path), path);
}

std::vector<ScanRecord> loadLms(const std::string& path) { return parseLms(readFile(path), path); }

Playback::Playback(std::vector<double> times_s, bool loop) : loop_(loop) {
  if (times_s.empty()) throw RecordingError("playback of an empty recording");
  const double t0 = times_s.front();
  for (double& t : times_s) t -= t0;
  times_ = std::move(times_s);
  duration_s_ = times_.back();
  const double spacing =
      times_.size() > 1 ? duration_s_ / static_cast<double>(times_.size() - 1) : 0.1;
  period_s_ = duration_s_ + spacing;
}

long Playback::due(double t_s) const {
  if (t_s < 0.0) return -1;
  if (loop_) t_s = std::fmod(t_s, period_s_);
  const auto it = std::upper_bound(times_.begin(), times_.end(), t_s);
  return static_cast<long>(it - times_.begin()) - 1;
}

}  // namespace nav_drivers::recording
