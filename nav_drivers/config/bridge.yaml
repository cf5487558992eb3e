# nav_drivers/LcmBridgeNodelet parameters (private namespace). Robot geometry and limits
# (wheel radius and base, ticks per revolution, max wheel speed and acceleration) come
# from the world file's robot section, and the ultrasonic ring (count, cone, ranges) from
# its sensors.sonar, as for every node of the stack.
world_file: ""                  # required: nav_world file
lcm_url: "udpm://239.255.76.67:7667?ttl=0"   # LCM provider; memq:// in tests, file:// replays
control_rate_hz: 50.0           # Hz, [1, 1000]: motor commands sent at this rate
command_timeout_s: 0.25         # s, [0.01, 10]: older /wheel_cmd or /cmd_vel -> brake
encoder_timeout_s: 0.1          # s, [0.01, 10]: no valid encoder packet this long -> brake
status_timeout_s: 1.0           # s, [0.05, 60]: no status this long -> diagnostics error
max_packet_age_s: 0.5           # s, [0, 60]: packets older than this are stale; 0 = no check
counter_bits: 32                # [16, 32]: width of the microcontroller's encoder counters
max_plausible_speed_mps: 1.5    # m/s: a counter jump implying more is dropped (re-referenced)
speed_at_full_duty_mps: 0.6     # m/s: calibrated rim speed at duty 1 (feed-forward)
dead_band: 0.05                 # duty, [0, 0.9]: motor dead band (feed-forward)
kp_per_mps: 0.8                 # duty per m/s of wheel speed error
ki_per_m: 4.0                   # duty per metre of integrated speed error
integral_limit: 0.3             # duty: bound of the integral term
max_duty: 1.0                   # (0, 1]
min_supply_voltage_v: 20.0      # V: diagnostics warning below
odom_frame: odom
base_frame: base_link
publish_tf: true                # odom -> base_link
send_commands: true             # false: listen only (replaying a log through file://)
hardware_id: motor-microcontroller
motor_command_channel: NAV_MOTOR_CMD
encoders_channel: NAV_ENCODERS
sonar_channel: NAV_SONAR
status_channel: NAV_MCU_STATUS
