cmake_minimum_required(VERSION 3.10)
project(nav_description)

# Robot side: the robot's URDF and the launch file that publishes it.
find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
