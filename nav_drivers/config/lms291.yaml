# nav_drivers/Lms291DriverNodelet parameters (private namespace).
port: /dev/ttyS1            # serial device (or a sick_emulator pty link)
baud: 38400                 # 9600, 19200, 38400, or 500000 where the port has the divisor
connect_baud: 9600          # the sensor's rate after power-on
reply_timeout_s: 1.0        # s: mode change acknowledgement
data_timeout_s: 1.0         # s: no scan this long -> the sensor is set up again
reconnect_period_s: 1.0     # s
scan_time_s: 0.013333       # s: one mirror revolution (75 Hz)
range_max_m: 8.0            # m: the mm mode's range
frame_id: laser_link
