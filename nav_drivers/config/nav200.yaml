# nav_drivers/Nav200DriverNodelet parameters (private namespace).
protocol: nav200            # nav200: positioning mode, /nav200/pose; nav350_landmark: a NAV350-class
                            # device in landmark mode (CoLa-A), raw reflectors on /nav200/reflectors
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
# nav350_landmark only:
sensor_frame_id: nav200_link  # frame of the reflectors' range and bearing
revolution_s: 0.125         # s, [0, 2]: one head revolution (the scan's scan_time; stamp = receipt - latency_s - this)
angle_offset_rad: 0.0       # rad: added to the device's bearing (if its zero is not the sensor's x axis)
use_device_ids: false       # true when the device's landmark layout numbers reflectors as the world does
