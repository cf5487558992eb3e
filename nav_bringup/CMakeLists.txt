cmake_minimum_required(VERSION 3.10)
project(nav_bringup)

# Robot side: the launch files that bring the robot up (robot.launch) and the navigation
# they share with the simulator (navigation.launch). No code.
find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
