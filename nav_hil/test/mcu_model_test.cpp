// The firmware side (C) alone, then closed loop with the PC side (BaseBridge): duties from
// the bridge drive the C motor model, whose counters feed the bridge's odometry.
#include "mcu_model.h"
#include "nav_lcm_mcu_status_t.h"

#include <gtest/gtest.h>
#include <nav_drivers/base_bridge.h>

#include <cmath>
#include <limits>

namespace {

nav_lcm_motor_command_t command(int32_t seq, bool enable, double l, double r) {
  nav_lcm_motor_command_t c{};
  c.utime = 0;
  c.seq = seq;
  c.enable = enable ? 1 : 0;
  c.duty_left = static_cast<float>(l);
  c.duty_right = static_cast<float>(r);
  return c;
}

class McuModel : public ::testing::Test {
 protected:
  McuModel() {
    params_ = mcu_default_params();
    mcu_init(&mcu_, &params_);
  }
  void run(double from, double to) {
    for (double t = from; t < to - 1e-9; t += 0.001) mcu_step(&mcu_, t + 0.001, 0.001);
  }
  mcu_params_t params_;
  mcu_t mcu_;
};

TEST_F(McuModel, DefaultsAreValidAndBadParametersAreNamed) {
  const char* why = nullptr;
  EXPECT_EQ(mcu_check_params(&params_, &why), 0);
  mcu_params_t p = params_;
  p.counter_bits = 40;
  EXPECT_EQ(mcu_check_params(&p, &why), -1);
  EXPECT_NE(std::string(why).find("counter bits"), std::string::npos);
}

TEST_F(McuModel, SpeedSettlesAtTheSteadyStateWithTheTimeConstant) {
  auto c = command(0, true, 0.5, -0.5);
  ASSERT_EQ(mcu_apply_command(&mcu_, &c, 0.0), 1);
  const double v_inf = mcu_steady_speed(&params_, 0.5);
  EXPECT_NEAR(v_inf, 0.6 * (0.5 - 0.05) / 0.95, 1e-12);
  run(0.0, params_.time_constant_s);  // one time constant: 63 %
  EXPECT_NEAR(mcu_.motor[0].speed_mps, v_inf * (1.0 - std::exp(-1.0)), 1e-3);
  EXPECT_NEAR(mcu_.motor[1].speed_mps, -v_inf * (1.0 - std::exp(-1.0)), 1e-3);
}

TEST_F(McuModel, DeadBandAndSaturation) {
  EXPECT_EQ(mcu_steady_speed(&params_, 0.04), 0.0);
  EXPECT_DOUBLE_EQ(mcu_steady_speed(&params_, 1.0), 0.6);
  EXPECT_DOUBLE_EQ(mcu_steady_speed(&params_, -1.0), -0.6);
}

TEST_F(McuModel, WatchdogBrakesWhenCommandsStop) {
  auto c = command(0, true, 0.8, 0.8);
  mcu_apply_command(&mcu_, &c, 0.0);
  run(0.0, 0.29);
  EXPECT_FALSE(mcu_.watchdog_tripped);
  EXPECT_GT(mcu_.motor[0].speed_mps, 0.3);
  run(0.29, 0.31);  // past the 0.3 s period
  EXPECT_TRUE(mcu_.watchdog_tripped);
  run(0.31, 0.5);  // braked: ten brake time constants later the wheels stand
  EXPECT_LT(std::abs(mcu_.motor[0].speed_mps), 1e-3);
  c = command(1, true, 0.8, 0.8);
  EXPECT_EQ(mcu_apply_command(&mcu_, &c, 0.5), 1);  // a valid command re-arms it
  EXPECT_FALSE(mcu_.watchdog_tripped);
}

TEST_F(McuModel, BadCommandsAreRejectedAndDoNotFeedTheWatchdog) {
  auto c = command(5, true, 0.3, 0.3);
  ASSERT_EQ(mcu_apply_command(&mcu_, &c, 0.0), 1);
  auto nan = command(6, true, std::numeric_limits<double>::quiet_NaN(), 0.3);
  auto big = command(7, true, 1.5, 0.3);
  auto old = command(5, true, 0.3, 0.3);
  EXPECT_EQ(mcu_apply_command(&mcu_, &nan, 0.2), 0);
  EXPECT_EQ(mcu_apply_command(&mcu_, &big, 0.2), 0);
  EXPECT_EQ(mcu_apply_command(&mcu_, &old, 0.2), 0);
  EXPECT_EQ(mcu_.commands_rejected, 3);
  EXPECT_NE(mcu_.fault_flags & NAV_LCM_MCU_STATUS_T_FAULT_BAD_COMMAND, 0);
  run(0.0, 0.35);
  EXPECT_TRUE(mcu_.watchdog_tripped);  // fed last at t = 0
}

TEST_F(McuModel, CountersWrapAtTheirWidth) {
  params_.counter_bits = 16;
  mcu_init(&mcu_, &params_);
  mcu_.motor[0].angle_rad = 2.0 * M_PI * (65536.0 + 10.5) / params_.ticks_per_rev;
  EXPECT_EQ(mcu_ticks(&mcu_, 0), 10);
  mcu_.motor[0].angle_rad = -2.0 * M_PI * 3.5 / params_.ticks_per_rev;
  EXPECT_EQ(mcu_ticks(&mcu_, 0), 65536 - 4);
}

TEST_F(McuModel, ClosedLoopWithTheBridgeHoldsTheSpeed) {
  // PC side at 50 Hz, firmware at 1 kHz, both in one loop on a shared clock. The bridge's
  // feed-forward is calibrated for the default motor; a 20 % weaker motor is the PI's job.
  params_.speed_at_full_duty_mps = 0.48;
  params_.counter_bits = 16;  // and the odometry unwraps through several wraps
  params_.ticks_per_rev = 65536;
  mcu_init(&mcu_, &params_);
  nav_drivers::BridgeOptions o;  // the paper's robot, the emulated motor's counters
  o.odometry.wheel_radius_m = 0.075;
  o.odometry.wheel_base_m = 0.40;
  o.control.max_speed_mps = 0.5;
  o.control.max_accel_mps2 = 1.0;
  o.odometry.counter_bits = 16;
  o.odometry.encoder_ticks_per_rev = 65536;
  nav_drivers::BaseBridge bridge(o);
  double t = 1000.0;
  int32_t enc_seq = 0;
  double max_error_late = 0.0;
  double sampled_angle[2] = {0.0, 0.0};
  for (int k = 0; k < 400; ++k) {  // 8 s
    sampled_angle[0] = mcu_.motor[0].angle_rad;
    sampled_angle[1] = mcu_.motor[1].angle_rad;
    bridge.setWheelSpeeds(t, 0.3, 0.4);
    const auto enc = nav_drivers::encode(nav_lcm::wheel_encoders_t{[&] {
      nav_lcm::wheel_encoders_t e;
      e.utime = nav_drivers::toUtime(t);
      e.seq = enc_seq++;
      e.left_ticks = mcu_ticks(&mcu_, 0);
      e.right_ticks = mcu_ticks(&mcu_, 1);
      return e;
    }()});
    ASSERT_TRUE(bridge.onEncoderPacket(t, enc.data(), enc.size()).accepted) << k;
    const nav_drivers::MotorCommand c = bridge.control(t, 0.02);
    const auto cmd = command(c.seq, c.enable, c.duty_left, c.duty_right);
    mcu_apply_command(&mcu_, &cmd, t);
    for (int i = 0; i < 20; ++i) {
      t += 0.001;
      mcu_step(&mcu_, t, 0.001);
    }
    if (k > 200) {
      max_error_late = std::max({max_error_late, std::abs(mcu_.motor[0].speed_mps - 0.3),
                                 std::abs(mcu_.motor[1].speed_mps - 0.4)});
    }
  }
  EXPECT_LT(max_error_late, 0.01);  // within 1 cm/s after 4 s, on the weaker motor
  // Odometry followed the wheels through the 16-bit wraps (2.3 m and 3.1 m of rim: 4.9
  // and 6.6 revolutions of 65536 ticks): the wheel angle at the last sample, to within two ticks
  // (the first sample's floor and the last one's).
  const double tick_rad = 2.0 * M_PI / params_.ticks_per_rev;
  EXPECT_NEAR(bridge.odometry().left_rad, sampled_angle[0], 2.0 * tick_rad);
  EXPECT_NEAR(bridge.odometry().right_rad, sampled_angle[1], 2.0 * tick_rad);
  EXPECT_GT(sampled_angle[1] / (2.0 * M_PI) * params_.ticks_per_rev, 6 * 65536.0);
  EXPECT_FALSE(mcu_.watchdog_tripped);
}

}  // namespace
