/* The motor/PWM microcontroller's logic, in C as the firmware would be: two DC motors
 * driven by PWM, their quadrature counters, the command checks and the watchdog. No I/O:
 * mcu_emulator.c moves the LCM packets, and the gtests call these functions directly.
 *
 * Motor model, per wheel (rim speed v, duty d in [-1, 1]):
 *   effective duty  e = sign(d) max(0, |d| - dead_band) / (1 - dead_band)   (saturated at 1)
 *   dv/dt = (speed_at_full_duty e - v) / time_constant       driving
 *   dv/dt = -v / brake_time_constant                          braked (enable = 0 or watchdog)
 *   wheel angle += v / wheel_radius dt; ticks = floor(angle / 2 pi * ticks_per_rev),
 *   reported modulo 2^counter_bits as the counter hardware would.
 * Watchdog: no valid command for longer than watchdog_period_s -> both motors braked and
 * watchdog_tripped set, until the next valid command. It runs whatever the PC does. */
#ifndef NAV_DRIVERS_MCU_MODEL_H
#define NAV_DRIVERS_MCU_MODEL_H

#include <stdint.h>

#include "nav_lcm_motor_command_t.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double speed_at_full_duty_mps; /* steady rim speed at duty 1 */
  double dead_band;              /* duty below which the motor does not turn */
  double time_constant_s;        /* driving: first-order lag of the rim speed */
  double brake_time_constant_s;  /* braked */
  double wheel_radius_m;
  int32_t ticks_per_rev;
  int32_t counter_bits; /* 16..32 */
  double watchdog_period_s;
  double supply_voltage_v;
} mcu_params_t;

typedef struct {
  double speed_mps;
  double angle_rad;
  double duty; /* last applied, 0 when braked */
} mcu_motor_t;

typedef struct {
  mcu_params_t params;
  mcu_motor_t motor[2]; /* 0 left, 1 right */
  int enabled;          /* the last applied command enabled the motors */
  int watchdog_tripped;
  double last_valid_command_s; /* < 0: none yet */
  int32_t last_seq;            /* -1: none yet */
  int32_t commands_applied;
  int32_t commands_rejected;
  int32_t fault_flags;
} mcu_t;

/* The defaults of mcu_emulator (robot of SPEC.md's worlds). */
mcu_params_t mcu_default_params(void);
/* 0 when the parameters are usable, else -1 with a reason in *why. */
int mcu_check_params(const mcu_params_t* p, const char** why);
void mcu_init(mcu_t* m, const mcu_params_t* p);

/* Takes a decoded command at time now_s (seconds). Returns 1 when applied, 0 when
 * rejected (non-finite or out-of-range duty, or a seq not newer than the last applied);
 * a rejected command does not feed the watchdog and sets FAULT_BAD_COMMAND. */
int mcu_apply_command(mcu_t* m, const nav_lcm_motor_command_t* cmd, double now_s);

/* Advances both motors by dt_s at time now_s (after the step), watchdog first. */
void mcu_step(mcu_t* m, double now_s, double dt_s);

/* The counter of one wheel as the hardware reports it (wrapped to counter_bits, as a
 * two's-complement int32 for 32 bits, in [0, 2^bits) for fewer). */
int32_t mcu_ticks(const mcu_t* m, int wheel);

/* The steady-state rim speed for a duty (the feed-forward's inverse). */
double mcu_steady_speed(const mcu_params_t* p, double duty);

#ifdef __cplusplus
}
#endif

#endif /* NAV_DRIVERS_MCU_MODEL_H */
