// The bridge's own share of the latencies (the ROS and UDP legs are measured end to end
// by test/test_hil.py's latency probe): an encoder packet from raw bytes to the odometry
// state, and a control period from the wheel target to the encoded motor command, each
// also through an in-process LCM (memq://) publish + handle.
#include <benchmark/benchmark.h>
#include <nav_drivers/base_bridge.h>
#include <nav_drivers/lcm_raw.h>
#include <lcm/lcm-cpp.hpp>

namespace {

using nav_drivers::BaseBridge;
using nav_drivers::BridgeOptions;

void BM_EncoderPacketToOdometry(benchmark::State& state) {
  BaseBridge bridge(BridgeOptions{});
  double t = 1000.0;
  int32_t seq = 0, ticks = 0;
  for (auto _ : state) {
    t += 0.01;
    ticks += 10;
    const auto p =
        nav_drivers::encode(nav_drivers::toLcm(nav_drivers::EncoderSample{t, seq++, ticks, ticks}));
    benchmark::DoNotOptimize(bridge.onEncoderPacket(t, p.data(), p.size()));
  }
}
BENCHMARK(BM_EncoderPacketToOdometry);

void BM_ControlToMotorPacket(benchmark::State& state) {
  BaseBridge bridge(BridgeOptions{});
  double t = 1000.0;
  const auto p = nav_drivers::encode(nav_drivers::toLcm(nav_drivers::EncoderSample{t, 0, 0, 0}));
  bridge.onEncoderPacket(t, p.data(), p.size());
  for (auto _ : state) {
    bridge.setWheelSpeeds(t, 0.3, 0.3);
    benchmark::DoNotOptimize(nav_drivers::encode(nav_drivers::toLcm(bridge.control(t, 0.02))));
  }
}
BENCHMARK(BM_ControlToMotorPacket);

struct Sink {
  void onRaw(const lcm_recv_buf_t* rbuf, const char* /*channel*/) {
    benchmark::DoNotOptimize(
        bridge->onEncoderPacket(t, rbuf->data, static_cast<size_t>(rbuf->data_size)));
  }
  BaseBridge* bridge;
  double t;
};

void BM_MemqEncoderRoundTrip(benchmark::State& state) {
  lcm::LCM lcm("memq://");
  BridgeOptions o;
  o.max_packet_age_s = 0.0;
  BaseBridge bridge(o);
  Sink sink{&bridge, 1000.0};
  nav_drivers::subscribeRaw<Sink, &Sink::onRaw>(lcm, "NAV_ENCODERS", &sink);
  int32_t seq = 0;
  for (auto _ : state) {
    sink.t += 0.01;
    const auto msg =
        nav_drivers::toLcm(nav_drivers::EncoderSample{sink.t, seq++, seq * 10, seq * 10});
    lcm.publish("NAV_ENCODERS", &msg);
    lcm.handle();
  }
}
BENCHMARK(BM_MemqEncoderRoundTrip);

}  // namespace

BENCHMARK_MAIN();
