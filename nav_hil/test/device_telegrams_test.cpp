// The SICK emulators against the golden telegrams (nav_drivers/test/golden_telegrams.h,
// written out from the devices' published layouts): the NAV200 and LMS291 device loops
// over a real pseudo-terminal, opened by the drivers' own SerialPort, answer the golden
// requests with exactly the golden bytes; the NAV350's landmark data for a revolution is
// the golden answer, and the driver reads that answer back to the revolution's values.
// The emulators and the drivers share the codec: these bytes are what keeps a misreading
// of a layout on both sides from passing.
#include <gtest/gtest.h>
#include <nav_drivers/nav350_protocol.h>
#include <nav_drivers/serial_port.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "golden_telegrams.h"
#include "lms291_device.h"
#include "nav200_device.h"
#include "nav350_device.h"

namespace nav_hil::emulator {
namespace {

namespace golden = nav_drivers::golden;
using Bytes = golden::Bytes;

/// A device loop on a fresh pty in its own thread, until the test ends.
class DeviceOnPty {
 public:
  template <class Loop>
  explicit DeviceOnPty(Loop loop) : link_(linkPath()), pty_(link_), faults_(options_) {
    pty_.open();
    thread_ = std::thread([this, loop] { loop(options_, running_, pty_, faults_); });
    port_.open(link_, 9600);
  }
  ~DeviceOnPty() {
    done_ = true;
    thread_.join();
  }
  DeviceOnPty(const DeviceOnPty&) = delete;
  DeviceOnPty& operator=(const DeviceOnPty&) = delete;

  void send(const Bytes& bytes) { ASSERT_TRUE(port_.write(bytes)); }
  /// The first `n` bytes that arrive within 5 s (fewer on a timeout).
  Bytes receive(size_t n) {
    Bytes got;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (got.size() < n && std::chrono::steady_clock::now() < until) {
      const auto part = port_.read(n - got.size(), 100);
      got.insert(got.end(), part.begin(), part.end());
    }
    return got;
  }

 private:
  static std::string linkPath() {
    static int count = 0;
    return ::testing::TempDir() + "nav_hil_golden_" + std::to_string(::getpid()) + "_" +
           std::to_string(count++);
  }

  Options options_;  // no faults, no vanishing, no duration limit
  std::string link_;
  Pty pty_;
  FaultInjector faults_;
  std::atomic<bool> done_{false};
  Running running_ = [this](double /*t*/) { return !done_.load(); };
  std::thread thread_;
  nav_drivers::SerialPort port_;
};

TEST(Nav200Emulator, AnswersThePositionRequestsWithTheGoldenReply) {
  nav_drivers::nav200::Position fix;
  fix.x_m = 1.0;
  fix.y_m = -0.002;
  fix.heading_rad = M_PI / 2.0;
  fix.quality = 80;
  fix.reflectors = 5;
  const Nav200Source source = [fix](double /*t*/) { return std::optional(fix); };
  DeviceOnPty device([&source](const Options& o, const Running& r, Pty& p, FaultInjector& f) {
    runNav200(o, source, r, p, f);
  });
  device.send(golden::kNav200PositionRequest);
  EXPECT_EQ(device.receive(golden::kNav200PositionReply.size()), golden::kNav200PositionReply);
  device.send(golden::kNav200PositionWithSpeedRequest);
  EXPECT_EQ(device.receive(golden::kNav200PositionReply.size()), golden::kNav200PositionReply);
}

TEST(Lms291Emulator, AcknowledgesContinuousModeAndStreamsTheGoldenScan) {
  const std::vector<double> ranges{1.0, INFINITY, 0.25};
  const LmsSource source = [&ranges](double /*t*/) { return &ranges; };
  DeviceOnPty device([&source](const Options& o, const Running& r, Pty& p, FaultInjector& f) {
    runLms(o, source, r, p, f);
  });
  device.send(golden::kLmsContinuousRequest);
  EXPECT_EQ(device.receive(golden::kLmsModeChangeReply.size()), golden::kLmsModeChangeReply);
  // Streaming now: scan after scan, each the golden one.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(device.receive(golden::kLmsThreeValueScan.size()), golden::kLmsThreeValueScan)
        << "scan " << i;
  }
}

TEST(Nav350Emulator, ARevolutionIsTheGoldenAnswerAndTheDriverReadsItBack) {
  nav_sim::Nav200Scan scan;
  scan.stamp_s = 2.0;
  scan.scan_time_s = 0.125;
  scan.range_m = {8.0, 5.0};
  scan.bearing_rad = {M_PI / 2.0, M_PI};
  scan.id = {7, -1};
  namespace c = nav_drivers::nav350;
  const std::string golden_answer = golden::kNav350EmulatorAnswer;
  const auto sent = c::encode(c::landmarkDataAnswer(landmarkData(scan)));
  EXPECT_EQ(std::string(sent.begin(), sent.end()), golden_answer);

  c::Parser parser;
  const Bytes bytes(golden_answer.begin(), golden_answer.end());
  const auto telegrams = parser.feed(bytes.data(), bytes.size());
  ASSERT_EQ(telegrams.size(), 1U);
  const auto data = c::decodeLandmarkData(telegrams[0]);
  ASSERT_TRUE(data);
  ASSERT_EQ(data->reflectors.size(), 2U);
  EXPECT_EQ(data->reflectors[0].dist_mm, 8000);
  EXPECT_EQ(data->reflectors[0].phi_mdeg, 90000);
  EXPECT_EQ(data->reflectors[0].global_id, 7);
  EXPECT_EQ(data->reflectors[0].timestamp_ms, 2031);
  EXPECT_EQ(data->reflectors[1].dist_mm, 5000);
  EXPECT_EQ(data->reflectors[1].phi_mdeg, 180000);
  EXPECT_EQ(data->reflectors[1].global_id, 0);
  EXPECT_EQ(data->reflectors[1].timestamp_ms, 2063);
}

}  // namespace
}  // namespace nav_hil::emulator
