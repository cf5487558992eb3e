// sick_emulator: a SICK NAV200 or LMS291 on a pseudo-terminal, fed by nav_sim's simulator
// in a nav_world world (the robot drives a slow circle from the world's start) or by a
// recording of a real device's output (nav_drivers/recording.h; `bag_to_recording` writes
// one from a rosbag), with fault injection. The drivers talk to it exactly as to the
// device on RS-232.
//
//   rosrun nav_hil sick_emulator --device nav200 --link /tmp/nav200
//       (--world W.yaml | --recording FILE [--loop 1])
//       [--corrupt P] [--truncate P] [--bad-checksum P] [--noise P]
//       [--vanish-at S --vanish-for S] [--seed N] [--duration-s S]
//
// A recording is played back in real time from the emulator's start: each NAV200 request
// is answered with the record due then, the LMS291 streams the scan due then. Without
// --loop the emulator ends one record spacing after the last record.
//
// --link is a symbolic link to the pty's slave side (what the driver opens as its port).
// Fault probabilities apply per reply telegram: one byte flipped, the telegram cut short,
// its checksum broken, or a burst of 1..40 random bytes sent before it. --vanish-at closes
// the port (the link disappears) at that time for --vanish-for seconds, then a new pty
// appears under the same link, as a USB-serial adapter that is pulled and plugged again.
//
// NAV350 (--device nav350, a landmark-mode device speaking CoLa-A): answers
// mNEVAChangeState, and mNLMDGetData in the landmark state with the reflectors of the
// simulator's head revolutions (range, bearing, the world's id as global id; wait 1 holds
// the answer until the next revolution is complete); sFA 4 outside the landmark state,
// sFA 2 for anything else.
// NAV200: answers standby 'S','A', download 'D','A' / 'D','R', positioning 'P','A', and
// position requests 'P','P' / 'P','v' with the simulator's positioning-mode pose (the
// head's quality, 0xFE when fewer than three reflectors are visible); anything else gets
// an error telegram. LMS291: answers mode changes (0x20: baud rates, continuous output)
// with ACK + 0xA0, then streams 0xB0 scans of 181 values in mm, no faster than the baud
// rate allows (about 10 scans/s at 38400 baud).
#include <nav_drivers/lms2xx_protocol.h>
#include <nav_drivers/nav200_protocol.h>
#include <nav_drivers/nav350_protocol.h>
#include <nav_drivers/recording.h>
#include <nav_sim/simulator.h>
#include <nav_world/world.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int /*sig*/) { g_stop = 1; }

struct Options {
  std::string device, link, world, recording;
  bool loop = false;
  double corrupt = 0.0, truncate = 0.0, bad_checksum = 0.0, noise = 0.0;
  double vanish_at_s = -1.0, vanish_for_s = 1.0, duration_s = 0.0;
  unsigned seed = 1;
};

double now() {
  using std::chrono::steady_clock;
  return std::chrono::duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// The pseudo-terminal: the master is ours, the slave's path is published as --link.
class Pty {
 public:
  explicit Pty(std::string link) : link_(std::move(link)) {}
  ~Pty() { close(); }
  void open() {
    int master = -1, slave = -1;
    if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
      throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
    }
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);  // bytes as they are: no echo, no line editing, no CR/LF translation
    tcsetattr(slave, TCSANOW, &t);
    master_ = master;
    slave_ = slave;  // kept open, so the master never sees EIO while the driver reconnects
    const char* name = ttyname(slave);
    ::unlink(link_.c_str());
    if (!name || ::symlink(name, link_.c_str()) != 0) {
      throw std::runtime_error("cannot link " + link_ + " to the pty");
    }
    std::printf("sick_emulator: %s -> %s\n", link_.c_str(), name);
  }
  void close() {
    ::unlink(link_.c_str());
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
    master_ = slave_ = -1;
  }
  bool isOpen() const { return master_ >= 0; }
  /// Bytes from the driver within timeout_ms (empty on timeout).
  std::vector<uint8_t> read(int timeout_ms) {
    pollfd p{master_, POLLIN, 0};
    std::vector<uint8_t> out;
    if (::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN)) {
      uint8_t buf[512];
      const ssize_t n = ::read(master_, buf, sizeof(buf));
      if (n > 0) out.assign(buf, buf + n);
    }
    return out;
  }
  void write(const std::vector<uint8_t>& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;  // nobody reads: the bytes are lost, as on a real line
      done += static_cast<size_t>(n);
    }
  }

 private:
  std::string link_;
  int master_ = -1, slave_ = -1;
};

/// --vanish-at / --vanish-for: the port closes once at `at_s` and a new pty comes back
/// under the same link `for_s` later.
class VanishSchedule {
 public:
  enum class Event { kNone, kGone, kBack };
  explicit VanishSchedule(const Options& o) : at_s_(o.vanish_at_s), for_s_(o.vanish_for_s) {}
  Event update(double t, Pty& pty) {
    if (at_s_ >= 0.0 && !vanished_ && t >= at_s_) {
      pty.close();
      vanished_ = true;
      std::printf("sick_emulator: port gone for %.1f s\n", for_s_);
      return Event::kGone;
    }
    if (vanished_ && !pty.isOpen() && t >= at_s_ + for_s_) {
      pty.open();
      return Event::kBack;
    }
    return Event::kNone;
  }

 private:
  double at_s_, for_s_;
  bool vanished_ = false;
};

/// Applies the configured faults to one telegram's bytes.
class FaultInjector {
 public:
  FaultInjector(const Options& o) : o_(o), rng_(o.seed) {}
  std::vector<uint8_t> apply(std::vector<uint8_t> bytes, size_t checksum_bytes) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<uint8_t> out;
    if (u(rng_) < o_.noise) {
      const int n = std::uniform_int_distribution<int>(1, 40)(rng_);
      for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(rng_()));
      ++noise_;
    }
    if (!bytes.empty() && u(rng_) < o_.corrupt) {
      bytes[std::uniform_int_distribution<size_t>(1, bytes.size() - 1)(rng_)] ^= 0x5A;
      ++corrupted_;
    }
    if (bytes.size() > checksum_bytes && u(rng_) < o_.bad_checksum) {
      bytes.back() ^= 0xFF;
      ++bad_checksums_;
    }
    if (bytes.size() > 2 && u(rng_) < o_.truncate) {
      bytes.resize(std::uniform_int_distribution<size_t>(1, bytes.size() - 1)(rng_));
      ++truncated_;
    }
    out.insert(out.end(), bytes.begin(), bytes.end());
    return out;
  }
  void report() const {
    std::printf(
        "sick_emulator: faults injected: %ld noise bursts, %ld corrupted, %ld bad "
        "checksums, %ld truncated\n",
        noise_, corrupted_, bad_checksums_, truncated_);
  }

 private:
  Options o_;
  std::mt19937 rng_;
  long noise_ = 0, corrupted_ = 0, bad_checksums_ = 0, truncated_ = 0;
};

/// What the device reports at time t (s since the start); nullopt: nothing yet.
using Nav200Source = std::function<std::optional<nav_drivers::nav200::Position>(double)>;
using LmsSource = std::function<const std::vector<double>*(double)>;
/// False once the source has nothing more to give (a recording played to its end).
using Running = std::function<bool(double)>;

/// The NAV200's replies to one request.
std::vector<nav_drivers::nav200::Telegram> nav200Reply(
    const nav_drivers::nav200::Telegram& req,
    const std::optional<nav_drivers::nav200::Position>& position) {
  namespace n = nav_drivers::nav200;
  const std::string key{req.mode, req.function};
  if (key == "SA" || key == "DA" || key == "PA") return {{req.mode, req.function, {}}};
  if (key == "DR" && req.data.size() == 10) return {{'D', 'R', {req.data[0], req.data[1]}}};
  if ((key == "PP" && req.data.empty()) || (key == "Pv" && req.data.size() == 4)) {
    n::Position p;
    if (position) {
      p = *position;
    } else {
      p.quality = n::kQualityInvalid;
    }
    return {n::positionReply(p)};
  }
  // Unknown command (group 1: telegram traffic; code 1: unknown command).
  return {n::errorReply(req.mode, n::Error{req.function, 1, 1, 1})};
}

/// The simulator's positioning-mode pose, the world moving on in real time.
Nav200Source simNav200(nav_sim::Simulator& sim) {
  return
      [&sim, sim_t = 0.0, last = std::optional<nav_drivers::nav200::Position>{}](double t) mutable {
        namespace n = nav_drivers::nav200;
        if (t > sim_t) {
          sim.step(t - sim_t);
          sim_t = t;
          for (const auto& pose : sim.takePoses()) {
            n::Position p;
            p.x_m = pose.sensor.x;
            p.y_m = pose.sensor.y;
            p.heading_rad = pose.sensor.yaw;
            p.reflectors = pose.quality;
            p.quality =
                pose.quality >= 3 ? std::min(100, 40 + 10 * pose.quality) : n::kQualityNoPosition;
            last = p;
          }
          sim.takeScans();
          sim.takeSonar();
          sim.takeLaser();
        }
        return last;
      };
}

int runNav200(const Options& o, const Nav200Source& source, const Running& running, Pty& pty,
              FaultInjector& faults) {
  namespace n = nav_drivers::nav200;
  n::Parser parser;
  long requests = 0;
  const double start = now();
  VanishSchedule vanish(o);
  while (!g_stop && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    if (!running(t)) {
      std::printf("sick_emulator: the recording is over\n");
      break;
    }
    if (vanish.update(t, pty) == VanishSchedule::Event::kBack) parser = n::Parser{};
    const auto position = source(t);
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(10);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      ++requests;
      for (const auto& reply : nav200Reply(req, position)) {
        pty.write(faults.apply(n::encode(reply), 1));
      }
    }
  }
  std::printf("sick_emulator: nav200 answered %ld requests\n", requests);
  return 0;
}

/// The simulator's latest LMS291 scan, the world moving on in real time.
LmsSource simLms(nav_sim::Simulator& sim) {
  return [&sim, sim_t = 0.0, latest = std::vector<double>{}](double t) mutable {
    if (t > sim_t) {
      sim.step(t - sim_t);
      sim_t = t;
      for (auto& s : sim.takeLaser()) latest.assign(s.ranges.begin(), s.ranges.end());
      sim.takePoses();
      sim.takeScans();
      sim.takeSonar();
    }
    return latest.empty() ? nullptr : &latest;
  };
}

int runLms(const Options& o, const LmsSource& source, const Running& running, Pty& pty,
           FaultInjector& faults) {
  namespace l = nav_drivers::lms2xx;
  l::Parser parser;
  bool streaming = false;
  int baud = 9600;
  double next_send_t = 0.0;
  long scans = 0;
  const double start = now();
  VanishSchedule vanish(o);
  while (!g_stop && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    if (!running(t)) {
      std::printf("sick_emulator: the recording is over\n");
      break;
    }
    const auto event = vanish.update(t, pty);
    if (event == VanishSchedule::Event::kGone) {
      streaming = false;  // a power-cycled sensor starts over: 9600 baud, no output
      baud = 9600;
    } else if (event == VanishSchedule::Event::kBack) {
      parser = l::Parser{};
    }
    const std::vector<double>* latest = source(t);
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(2);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      if (req.command != l::kCmdChangeMode || req.data.size() != 1) {
        pty.write({0x15});  // NAK
        continue;
      }
      const uint8_t mode = req.data[0];
      const uint8_t status = 0x10;
      pty.write({0x06});  // ACK, then the 0xA0 reply
      pty.write(
          faults.apply(l::encode({l::kAddressSensor, l::kReplyChangeMode, {0x00, status}}), 2));
      if (mode == l::kModeContinuous) streaming = true;
      if (mode == 0x25) streaming = false;
      if (mode == l::kMode38400) baud = 38400;
      if (mode == l::kMode19200) baud = 19200;
      if (mode == l::kMode9600) baud = 9600;
      if (mode == l::kMode500k) baud = 500000;
    }
    if (streaming && latest && t >= next_send_t) {
      const auto telegram = l::encode(l::scanReply(*latest));
      pty.write(faults.apply(telegram, 2));
      ++scans;
      // 10 bits a byte on the line: the next scan when this one has gone out.
      next_send_t = t + static_cast<double>(telegram.size()) * 10.0 / baud;
    }
  }
  std::printf("sick_emulator: lms291 sent %ld scans\n", scans);
  return 0;
}

/// A NAV350-class device in landmark mode (CoLa-A): the simulator's NAV200 head scans
/// (one per revolution) as raw reflector range and bearing.
int runNav350(const Options& o, nav_sim::Simulator& sim, Pty& pty, FaultInjector& faults) {
  namespace c = nav_drivers::nav350;
  c::Parser parser;
  int state = c::kStateStandby;
  std::optional<nav_sim::Nav200Scan> latest;
  bool waiting = false;  // a "wait for the next revolution" request is pending
  long requests = 0, answers = 0;
  const double start = now();
  double sim_t = 0.0;
  VanishSchedule vanish(o);
  const auto answer = [&](const nav_sim::Nav200Scan& scan) {
    c::LandmarkData d;
    d.wait = 1;
    for (size_t i = 0; i < scan.range_m.size(); ++i) {
      c::Reflector f;
      f.has_polar = true;
      f.dist_mm = std::lround(scan.range_m[i] * 1000.0);
      f.phi_mdeg = std::lround(scan.bearing_rad[i] * 180000.0 / M_PI) % 360000;
      f.has_optional = true;
      f.local_id = static_cast<long long>(i) + 1;
      f.global_id = scan.id[i] >= 0 ? scan.id[i] : 0;
      f.quality = 100;
      f.timestamp_ms = std::lround(
          (scan.stamp_s + scan.scan_time_s * scan.bearing_rad[i] / (2.0 * M_PI)) * 1000.0);
      d.reflectors.push_back(f);
    }
    pty.write(faults.apply(c::encode(c::landmarkDataAnswer(d)), 1));
    ++answers;
  };
  while (!g_stop && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    const auto event = vanish.update(t, pty);
    if (event == VanishSchedule::Event::kGone) {
      state = c::kStateStandby;  // a power-cycled device starts in standby
      waiting = false;
    } else if (event == VanishSchedule::Event::kBack) {
      parser = c::Parser{};
    }
    if (t > sim_t) {
      sim.step(t - sim_t);
      sim_t = t;
      auto scans = sim.takeScans();
      sim.takePoses();
      sim.takeSonar();
      sim.takeLaser();
      if (!scans.empty()) {
        latest = std::move(scans.back());
        if (waiting && pty.isOpen()) {
          answer(*latest);
          waiting = false;
        }
      }
    }
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(5);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      ++requests;
      if (req.size() == 3 && req[0] == "sMN" && req[1] == "mNEVAChangeState") {
        const auto s = c::parseNumber(req[2]);
        if (!s || *s < 0 || *s > 4) {
          pty.write(faults.apply(c::encode({"sFA", "5"}), 1));  // invalid data
          continue;
        }
        state = static_cast<int>(*s);
        pty.write(faults.apply(c::encode(c::changeStateAnswer({0, state})), 1));
      } else if (req.size() == 4 && req[0] == "sMN" && req[1] == "mNLMDGetData") {
        if (state != c::kStateLandmark) {
          pty.write(faults.apply(c::encode({"sFA", "4"}), 1));  // not in landmark mode
        } else if (req[2] == "1" || !latest) {
          waiting = true;
        } else {
          answer(*latest);
        }
      } else {
        pty.write(faults.apply(c::encode({"sFA", "2"}), 1));  // unknown method
      }
    }
  }
  std::printf("sick_emulator: nav350 answered %ld requests with %ld landmark telegrams\n", requests,
              answers);
  return 0;
}

void usage() {
  std::fprintf(stderr,
               "usage: sick_emulator --device nav200|nav350|lms291 --link PATH\n"
               "       (--world W.yaml | --recording FILE [--loop 1])\n"
               "       [--corrupt P] [--truncate P] [--bad-checksum P] [--noise P]\n"
               "       [--vanish-at S] [--vanish-for S] [--seed N] [--duration-s S]\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0) continue;  // roslaunch's __name:= and __log:=
    if (i + 1 >= argc) {
      usage();
      return 2;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--device")
        o.device = v;
      else if (a == "--link")
        o.link = v;
      else if (a == "--world")
        o.world = v;
      else if (a == "--recording")
        o.recording = v;
      else if (a == "--loop")
        o.loop = std::stoi(v) != 0;
      else if (a == "--corrupt")
        o.corrupt = std::stod(v);
      else if (a == "--truncate")
        o.truncate = std::stod(v);
      else if (a == "--bad-checksum")
        o.bad_checksum = std::stod(v);
      else if (a == "--noise")
        o.noise = std::stod(v);
      else if (a == "--vanish-at")
        o.vanish_at_s = std::stod(v);
      else if (a == "--vanish-for")
        o.vanish_for_s = std::stod(v);
      else if (a == "--seed")
        o.seed = static_cast<unsigned>(std::stoul(v));
      else if (a == "--duration-s")
        o.duration_s = std::stod(v);
      else {
        usage();
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "sick_emulator: EMULATOR_ARG: %s: '%s' is not a number\n", a.c_str(),
                   v.c_str());
      return 2;
    }
  }
  if ((o.device != "nav200" && o.device != "nav350" && o.device != "lms291") || o.link.empty() ||
      o.world.empty() == o.recording.empty()) {
    usage();
    return 2;
  }
  if (o.device == "nav350" && !o.recording.empty()) {
    std::fprintf(stderr, "sick_emulator: EMULATOR_ARG: recordings are for nav200 and lms291\n");
    return 2;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    namespace rec = nav_drivers::recording;
    std::unique_ptr<nav_sim::Simulator> sim;
    std::vector<rec::Nav200Record> nav200_records;
    std::vector<rec::ScanRecord> scan_records;
    std::vector<double> times;
    if (!o.world.empty()) {
      using namespace nav_world;
      const World world = loadWorld(
          o.world,
          kRoom | kRobot | kStart | kObstacles | kReflectors | kSensors | kDisturbances | kGoal,
          kGoal | kDisturbances | kObstacles);
      nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(world, nav_sim::SimOptions{});
      so.seed = o.seed;
      sim = std::make_unique<nav_sim::Simulator>(world, so);
      sim->command(0.1, 0.2);  // a slow left circle of 0.6 m radius
    } else if (o.device == "nav200") {
      nav200_records = rec::loadNav200(o.recording);  // RecordingError names file and line
      for (const auto& r : nav200_records) times.push_back(r.t_s);
    } else {
      scan_records = rec::loadLms(o.recording);
      for (const auto& r : scan_records) times.push_back(r.t_s);
    }
    std::optional<rec::Playback> playback;
    if (!times.empty()) {
      playback.emplace(times, o.loop);
      std::printf("sick_emulator: playing %zu records (%.1f s) of %s%s\n", times.size(),
                  playback->duration(), o.recording.c_str(), o.loop ? ", looped" : "");
    }
    const Running running = [&](double t) { return !playback || playback->running(t); };
    Pty pty(o.link);
    pty.open();
    FaultInjector faults(o);
    int rc = 0;
    if (o.device == "nav350") {
      rc = runNav350(o, *sim, pty, faults);
    } else if (o.device == "nav200") {
      Nav200Source source = sim ? simNav200(*sim) : [&](double t) {
        std::optional<nav_drivers::nav200::Position> p;
        const long i = playback->due(t);
        if (i < 0) return p;
        const auto& r = nav200_records[static_cast<size_t>(i)];
        p.emplace();
        p->x_m = r.x_m;
        p->y_m = r.y_m;
        p->heading_rad = r.heading_rad;
        p->quality = r.quality;
        p->reflectors = r.reflectors;
        return p;
      };
      rc = runNav200(o, source, running, pty, faults);
    } else {
      LmsSource source = sim ? simLms(*sim) : [&](double t) -> const std::vector<double>* {
        const long i = playback->due(t);
        return i < 0 ? nullptr : &scan_records[static_cast<size_t>(i)].ranges_m;
      };
      rc = runLms(o, source, running, pty, faults);
    }
    faults.report();
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sick_emulator: EMULATOR_FAILED: %s\n", e.what());
    return 1;
  }
}
