# Commanded (or measured) wheel speeds of a differential drive.
std_msgs/Header header       # stamp = when the command was computed; frame_id base_link
float64 left                 # m/s at the left wheel rim, forward positive
float64 right                # m/s at the right wheel rim, forward positive
