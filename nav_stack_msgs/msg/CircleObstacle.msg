# A circular obstacle, as the Tangent planner sees it (not inflated by the robot radius).
geometry_msgs/Point center   # m, in the array's frame (z unused, 0)
float64 radius               # m, not inflated
uint32 id                    # track id, stable while the obstacle is tracked
