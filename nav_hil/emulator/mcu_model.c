#include "mcu_model.h"

#include <math.h>
#include <string.h>

#include "nav_lcm_mcu_status_t.h"

static const double kTwoPi = 6.28318530717958647692;

mcu_params_t mcu_default_params(void) {
  mcu_params_t p;
  p.speed_at_full_duty_mps = 0.6;
  p.dead_band = 0.05;
  p.time_constant_s = 0.05;
  p.brake_time_constant_s = 0.02;
  p.wheel_radius_m = 0.075;
  p.ticks_per_rev = 2048;
  p.counter_bits = 32;
  p.watchdog_period_s = 0.3;
  p.supply_voltage_v = 24.0;
  return p;
}

int mcu_check_params(const mcu_params_t* p, const char** why) {
  const char* reason = 0;
  if (!(p->speed_at_full_duty_mps > 0.0))
    reason = "speed at full duty must be > 0";
  else if (!(p->dead_band >= 0.0 && p->dead_band < 1.0))
    reason = "dead band must be in [0, 1)";
  else if (!(p->time_constant_s > 0.0))
    reason = "time constant must be > 0";
  else if (!(p->brake_time_constant_s > 0.0))
    reason = "brake time constant must be > 0";
  else if (!(p->wheel_radius_m > 0.0))
    reason = "wheel radius must be > 0";
  else if (p->ticks_per_rev <= 0)
    reason = "ticks per revolution must be > 0";
  else if (p->counter_bits < 16 || p->counter_bits > 32)
    reason = "counter bits must be 16..32";
  else if (!(p->watchdog_period_s > 0.0))
    reason = "watchdog period must be > 0";
  else if (!(p->supply_voltage_v >= 0.0))
    reason = "supply voltage must be >= 0";
  if (why) *why = reason;
  return reason ? -1 : 0;
}

void mcu_init(mcu_t* m, const mcu_params_t* p) {
  memset(m, 0, sizeof(*m));
  m->params = *p;
  m->last_valid_command_s = -1.0;
  m->last_seq = -1;
}

double mcu_steady_speed(const mcu_params_t* p, double duty) {
  double magnitude = fabs(duty);
  if (magnitude > 1.0) magnitude = 1.0;
  magnitude = magnitude <= p->dead_band ? 0.0 : (magnitude - p->dead_band) / (1.0 - p->dead_band);
  return copysign(magnitude * p->speed_at_full_duty_mps, duty);
}

int mcu_apply_command(mcu_t* m, const nav_lcm_motor_command_t* cmd, double now_s) {
  /* (1) Checks: finite duties in [-1, 1], a sequence number newer than the last applied
   *     (modulo 2^32). Anything else is refused and does not feed the watchdog. */
  const double l = cmd->duty_left, r = cmd->duty_right;
  int ok = isfinite(l) && isfinite(r) && fabs(l) <= 1.0 && fabs(r) <= 1.0;
  if (ok && m->last_seq >= 0) {
    const int32_t diff = (int32_t)((uint32_t)cmd->seq - (uint32_t)m->last_seq);
    ok = diff > 0;
  }
  if (!ok) {
    ++m->commands_rejected;
    m->fault_flags |= NAV_LCM_MCU_STATUS_T_FAULT_BAD_COMMAND;
    return 0;
  }
  /* (2) Apply: the watchdog is fed by every valid command, enabled or not. */
  m->fault_flags &= ~NAV_LCM_MCU_STATUS_T_FAULT_BAD_COMMAND;
  m->last_seq = cmd->seq;
  m->last_valid_command_s = now_s;
  m->watchdog_tripped = 0;
  m->enabled = cmd->enable ? 1 : 0;
  m->motor[0].duty = m->enabled ? l : 0.0;
  m->motor[1].duty = m->enabled ? r : 0.0;
  ++m->commands_applied;
  return 1;
}

void mcu_step(mcu_t* m, double now_s, double dt_s) {
  int i;
  /* (1) Watchdog: no valid command for longer than its period -> brake both. */
  if (m->last_valid_command_s < 0.0 ||
      now_s - m->last_valid_command_s > m->params.watchdog_period_s) {
    if (m->last_valid_command_s >= 0.0) m->watchdog_tripped = 1;
    m->enabled = 0;
    m->motor[0].duty = m->motor[1].duty = 0.0;
  }
  /* (2) Motors: first-order lag towards the duty's steady speed, or braking to rest.
   *     Exact discretisation: v += (v_target - v)(1 - exp(-dt / tau)). */
  for (i = 0; i < 2; ++i) {
    mcu_motor_t* w = &m->motor[i];
    const double target = m->enabled ? mcu_steady_speed(&m->params, w->duty) : 0.0;
    const double tau = m->enabled ? m->params.time_constant_s : m->params.brake_time_constant_s;
    const double v0 = w->speed_mps;
    const double a = exp(-dt_s / tau);
    w->speed_mps = target + (v0 - target) * a;
    /* angle: integral of the speed over the step, exactly for the exponential */
    w->angle_rad += (target * dt_s + (v0 - target) * tau * (1.0 - a)) / m->params.wheel_radius_m;
  }
}

int32_t mcu_ticks(const mcu_t* m, int wheel) {
  const double ticks = floor(m->motor[wheel].angle_rad / kTwoPi * m->params.ticks_per_rev);
  /* The hardware counter: the low counter_bits bits of the cumulative count. */
  const int64_t count = (int64_t)ticks;
  const uint64_t mask =
      m->params.counter_bits >= 32 ? 0xffffffffULL : ((1ULL << m->params.counter_bits) - 1ULL);
  return (int32_t)(uint32_t)((uint64_t)count & mask);
}
