# Every circular obstacle currently known, in one frame.
std_msgs/Header header       # frame_id map
CircleObstacle[] obstacles
