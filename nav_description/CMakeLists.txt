cmake_minimum_required(VERSION 3.10)
project(nav_description)

# Robot side: the robot's URDF, generated from the world file (urdf_from_world, ROS-free),
# and the launch file that publishes it.
find_package(catkin REQUIRED COMPONENTS nav_world)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS nav_world
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS})

add_library(${PROJECT_NAME} src/urdf.cpp)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${catkin_LIBRARIES})

add_executable(urdf_from_world src/urdf_from_world_main.cpp)
target_link_libraries(urdf_from_world ${PROJECT_NAME} ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME} urdf_from_world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # robot_state_publisher's tf of the generated URDF against the world's mounts, on the
  # format's defaults (fig9) and on a robot with every mount moved (custom_mounts.yaml).
  add_rostest(test/description.test DEPENDENCIES urdf_from_world)
  add_rostest(test/description.test ARGS world:=${nav_world_SOURCE_PREFIX}/worlds/fig9.yaml case:=fig9
    DEPENDENCIES urdf_from_world)
endif()
