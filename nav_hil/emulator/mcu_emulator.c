/* mcu_emulator: the motor/PWM microcontroller and the ultrasonic board of the robot,
 * emulated on the PC over real LCM, written against the lcm-gen C types as the firmware
 * is. See mcu_model.h for the motor model and the watchdog.
 *
 *   rosrun nav_hil mcu_emulator [--lcm-url URL] [--watchdog-s 0.3] [--loss 0.3] ...
 *   (--help lists every option)
 *
 * Channels: receives NAV_MOTOR_CMD, publishes NAV_ENCODERS (100 Hz), NAV_MCU_STATUS
 * (10 Hz) and NAV_SONAR (10 Hz). With --sim it also publishes NAV_SIM_WHEELS (the true rim
 * speeds, 200 Hz) for nav_sim, and reports as sonar the ranges nav_sim measures in its
 * world (NAV_SIM_SONAR): the ring fires when the simulator's does, and each NAV_SONAR is
 * sent on its sweep's arrival, stamped at the sweep's time (a board that sent the last
 * sweep on a timer of its own would stamp readings up to a period old as new: 0-100 ms,
 * drifting). Without a simulator the sonar reports no echo (+inf) at 10 Hz.
 * --loss drops that fraction of the link's packets in both directions (commands in;
 * encoders, sonar, status out), the simulator's channels excepted.
 * Each board stamps its packets from a clock of its own, as firmware does: it reads
 * --clock-start-s at the emulator's start and runs --clock-drift-ppm slow (the ultrasonic
 * board: --sonar-clock-start-s, --sonar-clock-drift-ppm); the PC has to learn them.
 * Ends on SIGINT/SIGTERM, or after --duration-s. */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <lcm/lcm.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <time.h>

#include "mcu_model.h"
#include "nav_lcm_mcu_status_t.h"
#include "nav_lcm_motor_command_t.h"
#include "nav_lcm_sim_wheels_t.h"
#include "nav_lcm_sonar_ranges_t.h"
#include "nav_lcm_wheel_encoders_t.h"

#define MAX_SONAR 64

typedef struct {
  lcm_t* lcm;
  mcu_t mcu;
  double loss;
  unsigned seed;
  int sim;
  int sonar_count;
  float sonar[MAX_SONAR];
  long rx_commands, rx_dropped_by_loss, rx_bad_packets, rx_sim_sonar;
  long rx_last_seq; /* of the last command received (kept or lost on purpose), -1: none */
  long tx_packets, tx_dropped_by_loss; /* encoders, status, sonar: before the loss */
  const char* cmd_channel;
  double start_pc_s;                   /* the PC clock at the emulator's start */
  double mcu_clock_start_s, mcu_drift; /* the microcontroller clock: start (s), drift (+: slow) */
  double sonar_clock_start_s, sonar_drift;
  int32_t sonar_seq;
} emulator_t;

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) {
  (void)sig;
  g_stop = 1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int64_t utime_of(double t) { return (int64_t)llround(t * 1e6); }

/* A board's clock at PC time t: from its start value, running `drift` (ppm / 1e6) slow. */
static double board_clock(const emulator_t* e, double start, double drift, double t) {
  return start + (t - e->start_pc_s) * (1.0 - drift);
}

/* rand_r: deterministic for a seed, and the emulator is single-threaded. */
static int lose(emulator_t* e) {
  return e->loss > 0.0 && (double)rand_r(&e->seed) / ((double)RAND_MAX + 1.0) < e->loss;
}

/* An uplink packet (encoders, status, sonar): counted, then lost or sent. */
static int send_or_lose(emulator_t* e) {
  ++e->tx_packets;
  if (lose(e)) {
    ++e->tx_dropped_by_loss;
    return 0;
  }
  return 1;
}

static void on_command(const lcm_recv_buf_t* rbuf, const char* channel,
                       const nav_lcm_motor_command_t* msg, void* user) {
  emulator_t* e = (emulator_t*)user;
  (void)rbuf;
  (void)channel;
  e->rx_last_seq = msg->seq;
  if (lose(e)) {
    ++e->rx_dropped_by_loss;
    return;
  }
  ++e->rx_commands;
  mcu_apply_command(&e->mcu, msg, now_s());
}

static void publish_sonar(emulator_t* e, double t);

/* Raw handler for the simulator's sonar: the count is checked before the generated
 * decoder allocates an array of that size. The sweep is sent on at once, stamped at the
 * time nav_sim's link stamped it (the PC clock; its own arrival time if that is more than
 * 0.5 s away, a link that stalled or a clock that stepped). */
static void on_sim_sonar_raw(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  emulator_t* e = (emulator_t*)user;
  nav_lcm_sonar_ranges_t msg;
  const uint8_t* b = (const uint8_t*)rbuf->data;
  int i;
  (void)channel;
  if (rbuf->data_size < 22) {
    ++e->rx_bad_packets;
    return;
  }
  {
    const int16_t count = (int16_t)(uint16_t)((b[20] << 8) | b[21]);
    if (count != e->sonar_count) {
      ++e->rx_bad_packets;
      return;
    }
  }
  if (nav_lcm_sonar_ranges_t_decode(rbuf->data, 0, (int)rbuf->data_size, &msg) < 0) {
    ++e->rx_bad_packets;
    return;
  }
  for (i = 0; i < msg.count; ++i) e->sonar[i] = msg.range_m[i];
  ++e->rx_sim_sonar;
  {
    const double now = now_s();
    const double swept = 1e-6 * (double)msg.utime;
    publish_sonar(e, fabs(now - swept) <= 0.5 ? swept : now);
  }
  nav_lcm_sonar_ranges_t_decode_cleanup(&msg);
}

static void publish_encoders(emulator_t* e, double t, int32_t seq) {
  nav_lcm_wheel_encoders_t msg;
  msg.utime = utime_of(board_clock(e, e->mcu_clock_start_s, e->mcu_drift, t));
  msg.seq = seq;
  msg.left_ticks = mcu_ticks(&e->mcu, 0);
  msg.right_ticks = mcu_ticks(&e->mcu, 1);
  if (send_or_lose(e)) nav_lcm_wheel_encoders_t_publish(e->lcm, "NAV_ENCODERS", &msg);
}

static void publish_status(emulator_t* e, double t) {
  nav_lcm_mcu_status_t msg;
  msg.utime = utime_of(board_clock(e, e->mcu_clock_start_s, e->mcu_drift, t));
  msg.last_seq = e->mcu.last_seq;
  msg.watchdog_tripped = (int8_t)e->mcu.watchdog_tripped;
  msg.fault_flags = e->mcu.fault_flags;
  msg.supply_voltage = (float)e->mcu.params.supply_voltage_v;
  msg.commands_applied = e->mcu.commands_applied;
  msg.commands_rejected = e->mcu.commands_rejected;
  if (send_or_lose(e)) nav_lcm_mcu_status_t_publish(e->lcm, "NAV_MCU_STATUS", &msg);
}

/* The ring's ranges as measured at PC time t. */
static void publish_sonar(emulator_t* e, double t) {
  nav_lcm_sonar_ranges_t msg;
  msg.utime = utime_of(board_clock(e, e->sonar_clock_start_s, e->sonar_drift, t));
  msg.seq = e->sonar_seq++;
  msg.count = (int16_t)e->sonar_count;
  msg.range_m = e->sonar;
  if (send_or_lose(e)) nav_lcm_sonar_ranges_t_publish(e->lcm, "NAV_SONAR", &msg);
}

static void publish_sim_wheels(emulator_t* e, double t) {
  nav_lcm_sim_wheels_t msg;
  msg.utime = utime_of(t);
  msg.left_mps = e->mcu.motor[0].speed_mps;
  msg.right_mps = e->mcu.motor[1].speed_mps;
  nav_lcm_sim_wheels_t_publish(e->lcm, "NAV_SIM_WHEELS", &msg);
}

static void usage(FILE* out) {
  fprintf(out,
          "usage: mcu_emulator [options]\n"
          "  --lcm-url URL          LCM provider (default: LCM_DEFAULT_URL or udpm ttl=0)\n"
          "  --watchdog-s S         brake when no valid command for S seconds (0.3)\n"
          "  --time-constant-s S    motor speed lag (0.05)\n"
          "  --speed-at-full-duty V rim speed at duty 1, m/s (0.6)\n"
          "  --dead-band D          duty dead band (0.05)\n"
          "  --wheel-radius M       (0.075)\n"
          "  --ticks-per-rev N      (2048)\n"
          "  --counter-bits N       encoder counter width, 16..32 (32)\n"
          "  --sonar-count N        transducers (12)\n"
          "  --supply-voltage V     reported supply voltage (24.0)\n"
          "  --loss P               drop this fraction of link packets both ways (0)\n"
          "  --seed N               loss random seed (1)\n"
          "  --sim                  hardware-in-the-loop with nav_sim (NAV_SIM_* channels)\n"
          "  --duration-s S         stop after S seconds (0: until SIGINT)\n"
          "  --clock-start-s S      the microcontroller's clock at start, s (0)\n"
          "  --clock-drift-ppm P    ... running P ppm slow (100; negative: fast)\n"
          "  --sonar-clock-start-s S  the ultrasonic board's clock at start, s (0)\n"
          "  --sonar-clock-drift-ppm P  ... running P ppm slow (-50)\n");
}

static int parse_double(const char* text, const char* name, double* out) {
  char* end = 0;
  errno = 0;
  *out = strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0' || !isfinite(*out)) {
    fprintf(stderr, "mcu_emulator: EMULATOR_ARG: %s: '%s' is not a number\n", name, text);
    return -1;
  }
  return 0;
}

int main(int argc, char** argv) {
  static const struct option options[] = {{"lcm-url", required_argument, 0, 'u'},
                                          {"watchdog-s", required_argument, 0, 'w'},
                                          {"time-constant-s", required_argument, 0, 't'},
                                          {"speed-at-full-duty", required_argument, 0, 'v'},
                                          {"dead-band", required_argument, 0, 'd'},
                                          {"wheel-radius", required_argument, 0, 'r'},
                                          {"ticks-per-rev", required_argument, 0, 'k'},
                                          {"counter-bits", required_argument, 0, 'b'},
                                          {"sonar-count", required_argument, 0, 'n'},
                                          {"supply-voltage", required_argument, 0, 'V'},
                                          {"loss", required_argument, 0, 'l'},
                                          {"seed", required_argument, 0, 's'},
                                          {"sim", no_argument, 0, 'S'},
                                          {"duration-s", required_argument, 0, 'D'},
                                          {"clock-start-s", required_argument, 0, 'c'},
                                          {"clock-drift-ppm", required_argument, 0, 'p'},
                                          {"sonar-clock-start-s", required_argument, 0, 'C'},
                                          {"sonar-clock-drift-ppm", required_argument, 0, 'P'},
                                          {"help", no_argument, 0, 'h'},
                                          {0, 0, 0, 0}};
  emulator_t e;
  mcu_params_t p = mcu_default_params();
  const char* url = 0;
  const char* why = 0;
  double duration = 0.0, value = 0.0;
  nav_lcm_motor_command_t_subscription_t* cmd_sub = 0;
  lcm_subscription_t* sonar_sub = 0;
  int opt, i;
  memset(&e, 0, sizeof(e));
  e.seed = 1;
  e.rx_last_seq = -1;
  e.sonar_count = 12;
  e.mcu_drift = 100e-6;
  e.sonar_drift = -50e-6;
  while ((opt = getopt_long(argc, argv, "", options, 0)) != -1) {
    const char* name = opt == '?' ? "" : options[0].name;
    for (i = 0; options[i].name; ++i)
      if (options[i].val == opt) name = options[i].name;
    if (opt == 'h') {
      usage(stdout);
      return 0;
    }
    if (opt == '?') {
      usage(stderr);
      return 2;
    }
    if (opt == 'u') {
      url = optarg;
      continue;
    }
    if (opt == 'S') {
      e.sim = 1;
      continue;
    }
    if (parse_double(optarg, name, &value) != 0) return 2;
    switch (opt) {
      case 'w':
        p.watchdog_period_s = value;
        break;
      case 't':
        p.time_constant_s = value;
        break;
      case 'v':
        p.speed_at_full_duty_mps = value;
        break;
      case 'd':
        p.dead_band = value;
        break;
      case 'r':
        p.wheel_radius_m = value;
        break;
      case 'k':
        p.ticks_per_rev = (int32_t)value;
        break;
      case 'b':
        p.counter_bits = (int32_t)value;
        break;
      case 'n':
        e.sonar_count = (int)value;
        break;
      case 'V':
        p.supply_voltage_v = value;
        break;
      case 'l':
        e.loss = value;
        break;
      case 's':
        e.seed = (unsigned)value;
        break;
      case 'D':
        duration = value;
        break;
      case 'c':
        e.mcu_clock_start_s = value;
        break;
      case 'p':
        e.mcu_drift = value * 1e-6;
        break;
      case 'C':
        e.sonar_clock_start_s = value;
        break;
      case 'P':
        e.sonar_drift = value * 1e-6;
        break;
      default:
        usage(stderr);
        return 2;
    }
  }
  if (mcu_check_params(&p, &why) != 0) {
    fprintf(stderr, "mcu_emulator: EMULATOR_ARG: %s\n", why);
    return 2;
  }
  if (e.sonar_count < 0 || e.sonar_count > MAX_SONAR || !(e.loss >= 0.0 && e.loss < 1.0) ||
      duration < 0.0 || e.mcu_clock_start_s < 0.0 || e.sonar_clock_start_s < 0.0 ||
      fabs(e.mcu_drift) > 1e-3 || fabs(e.sonar_drift) > 1e-3) {
    fprintf(stderr,
            "mcu_emulator: EMULATOR_ARG: sonar count 0..64, loss in [0, 1), "
            "duration >= 0, clock starts >= 0, drifts within +-1000 ppm\n");
    return 2;
  }
  for (i = 0; i < MAX_SONAR; ++i) e.sonar[i] = INFINITY;
  mcu_init(&e.mcu, &p);
  e.lcm = lcm_create(url);
  if (!e.lcm) {
    fprintf(stderr, "mcu_emulator: EMULATOR_LCM: cannot open LCM URL '%s'\n",
            url ? url : "(default)");
    return 1;
  }
  cmd_sub = nav_lcm_motor_command_t_subscribe(e.lcm, "NAV_MOTOR_CMD", on_command, &e);
  if (e.sim) sonar_sub = lcm_subscribe(e.lcm, "NAV_SIM_SONAR", on_sim_sonar_raw, &e);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  setvbuf(stdout, 0, _IOLBF, 0);
  printf(
      "mcu_emulator: watchdog %.3f s, tau %.3f s, %d-bit counters, loss %.2f%s; clocks from "
      "%.3f s, %.0f ppm slow (microcontroller), %.3f s, %.0f ppm slow (ultrasonic board)\n",
      p.watchdog_period_s, p.time_constant_s, p.counter_bits, e.loss, e.sim ? ", with nav_sim" : "",
      e.mcu_clock_start_s, e.mcu_drift * 1e6, e.sonar_clock_start_s, e.sonar_drift * 1e6);

  {
    const double dt = 0.001; /* 1 kHz firmware tick */
    const double start = now_s();
    double next = start + dt, t = start, last = start;
    e.start_pc_s = start;
    long tick = 0;
    int32_t encoder_seq = 0;
    const int fd = lcm_get_fileno(e.lcm);
    while (!g_stop && (duration <= 0.0 || t - start < duration)) {
      /* (1) Serve LCM until the next tick is due. */
      for (;;) {
        const double wait = next - now_s();
        struct timeval tv;
        fd_set fds;
        if (wait <= 0.0) break;
        tv.tv_sec = (time_t)wait;
        tv.tv_usec = (suseconds_t)((wait - (double)tv.tv_sec) * 1e6);
        FD_ZERO(&fds);
        FD_SET(fd, &fds);
        if (select(fd + 1, &fds, 0, 0, &tv) > 0) lcm_handle(e.lcm);
        if (g_stop) break;
      }
      /* (2) Physics and watchdog, then the periodic outputs. */
      t = now_s();
      /* The time that really passed: a late tick integrates a longer step (the model's
       * discretisation is exact for any step), so that the counters follow the wheels
       * through a stall of this process as hardware counters do (and as nav_sim, which
       * integrates the same speeds over the same wall time, has the robot move). Not
       * across a step of the clock (over 1 s, or back). */
      {
        const double dt_s = t - last;
        mcu_step(&e.mcu, t, dt_s < 0.0 ? 0.0 : (dt_s > 1.0 ? 1.0 : dt_s));
      }
      last = t;
      ++tick;
      next += dt;
      if (next < t) next = t + dt; /* overrun (a slow machine): skip, don't burst */
      if (tick % 10 == 0) publish_encoders(&e, t, encoder_seq++);
      if (e.sim && tick % 5 == 0) publish_sim_wheels(&e, t);
      if (tick % 100 == 0) {
        publish_status(&e, t);
        if (!e.sim) publish_sonar(&e, t); /* with nav_sim: on each of its sweeps */
      }
    }
  }
  printf(
      "mcu_emulator: stopped; %ld commands (%ld lost on purpose), %ld applied, %ld "
      "rejected, %ld bad packets, %ld sim sonar sweeps; %ld packets sent (%ld lost on "
      "purpose); last command seq %ld\n",
      e.rx_commands + e.rx_dropped_by_loss, e.rx_dropped_by_loss, (long)e.mcu.commands_applied,
      (long)e.mcu.commands_rejected, e.rx_bad_packets, e.rx_sim_sonar, e.tx_packets,
      e.tx_dropped_by_loss, e.rx_last_seq);
  /* the generated subscribe allocates its wrapper: give it back (LeakSanitizer) */
  nav_lcm_motor_command_t_unsubscribe(e.lcm, cmd_sub);
  if (sonar_sub) lcm_unsubscribe(e.lcm, sonar_sub);
  lcm_destroy(e.lcm);
  return 0;
}
