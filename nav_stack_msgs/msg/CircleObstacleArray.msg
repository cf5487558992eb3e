# Every circular obstacle currently known, in one frame.
# header.stamp: the newest sensor reading the list accounts for. Obstacle detection
# publishes on every change and at least every report_period_s of readings, so a planner
# can tell that it is looking (an old stamp: detection is blind). Zero: no reading yet.
std_msgs/Header header       # frame_id map
CircleObstacle[] obstacles
