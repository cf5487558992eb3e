# The Fig. 7 route (fig7.yaml) without its disturbances: 7 laps of the Fig. 9 room, 80 m,
# about 210 s; everything else as fig7.yaml. Issue 17's long positioning-mode run, through
# robot.launch on the emulators at real time, in a private network namespace (as root):
#   unshare -n bash -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"' \
#     netns rosrun nav_sim run_scenario --world nav_world/worlds/fig7_steady.yaml \
#     --timeout 400 --out out/robot_fig7_steady \
#     --launch nav_hil/robot_emulated_scenario.launch --arg nav200_protocol:=nav200
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 1.20, y: 1.20, yaw: 0.0}
route: [{x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}, {x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}]
obstacles: []
reflectors:
  - {id: 1, x: 0.0, y: 1.0}
  - {id: 2, x: 0.0, y: 3.0}
  - {id: 3, x: 0.0, y: 5.0}
  - {id: 4, x: 2.5, y: 5.5}
  - {id: 5, x: 5.0, y: 4.5}
  - {id: 6, x: 5.0, y: 2.5}
  - {id: 7, x: 5.0, y: 0.5}
  - {id: 8, x: 2.0, y: 0.0}
sensors:
  nav200: {x: 0.0, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  # Realistic odometry (nav_world/README.md): slip, the left wheel 0.5 % larger, whole ticks.
  encoders: {slip_sigma: 0.05, left_wheel_radius_error: 0.005}
