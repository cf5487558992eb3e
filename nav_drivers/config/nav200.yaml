# nav_drivers/Nav200DriverNodelet parameters (private namespace).
port: /dev/ttyS0            # serial device (or a sick_emulator pty link)
baud: 19200                 # the NAV200's RS-232 rate
rate_hz: 8.0                # Hz, [0.1, 50]: position requests (one per head revolution)
latency_s: 0.0              # s, [0, 1]: subtracted from the receipt time for the stamp
reply_timeout_s: 0.5        # s: a request unanswered this long is a timeout (5 in a row: reconnect)
reconnect_period_s: 1.0     # s: between attempts to reopen a vanished port
pose_sigma_m: 0.005         # m: position sigma at quality 100 (scaled by 100 / quality)
pose_sigma_rad: 0.002       # rad: heading sigma at quality 100
min_quality: 30             # [0, 100]: poses of lower quality are reported, not published
use_speed: true             # Pv requests with the speed from /odom (else PP)
frame_id: map
world_file: ""              # nav_world file: its reflectors are downloaded on connect ("" = none)
