# One revolution of the NAV200 head in landmark mode: the reflectors it saw, as raw
# range and bearing in the sensor frame.
std_msgs/Header header   # frame_id nav200_link; stamp = when the head passed bearing 0
float32 scan_time        # s per revolution (counter-clockwise); 0 = all taken at stamp
float32[] range          # m, from the sensor's origin to the reflector
float32[] bearing        # rad in [0, 2 pi), counter-clockwise from the sensor's x axis
int32[] id               # reflector id in the map, -1 when unknown
# reflector i was seen at stamp + scan_time * bearing[i] / (2 pi)
# range, bearing and id have the same length.
