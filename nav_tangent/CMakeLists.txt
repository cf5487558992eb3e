cmake_minimum_required(VERSION 3.10)
project(nav_tangent)

set(CATKIN_DEPS
  diagnostic_updater geometry_msgs message_filters nav_msgs nav_ros_util nav_stack_msgs
  nav_world nodelet pluginlib roscpp sensor_msgs tf2 tf2_geometry_msgs tf2_ros
  visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3
)

# ROS-free core: geometry, exact and paper planners, replanning, obstacle detection, JSON.
# The core includes and links nav_world only (no ROS headers are included by it, though
# catkin's include path is shared by the whole package).
include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

add_library(${PROJECT_NAME}
  src/exact_planner.cpp
  src/geometry.cpp
  src/json.cpp
  src/obstacle_detector.cpp
  src/paper_planner.cpp
  src/path.cpp
  src/planner.cpp
  src/replanner.cpp
  src/time_limit.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} PUBLIC ${nav_world_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)

# ROS wrapper: the nodelet (src/ros/ is the only place that includes ROS headers).
add_library(${PROJECT_NAME}_nodelet
  src/ros/conversions.cpp
  src/ros/obstacle_detector_nodelet.cpp
  src/ros/obstacle_detector_ros.cpp
  src/ros/planner_nodelet.cpp
  src/ros/planner_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# rosrun nav_tangent plan --world W.yaml [--method exact|paper]
add_executable(${PROJECT_NAME}_plan src/plan_main.cpp)
set_target_properties(${PROJECT_NAME}_plan PROPERTIES OUTPUT_NAME plan)
target_link_libraries(${PROJECT_NAME}_plan ${PROJECT_NAME})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_plan
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name geometry obstacle_detector planner reading_sequencer replanner time_limit)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
  # Conversions round trips (message types only, no master).
  catkin_add_gtest(${PROJECT_NAME}_conversions_test test/conversions_test.cpp src/ros/conversions.cpp)
  target_link_libraries(${PROJECT_NAME}_conversions_test ${PROJECT_NAME} ${catkin_LIBRARIES} GTest::gtest_main)
  add_dependencies(${PROJECT_NAME}_conversions_test ${catkin_EXPORTED_TARGETS})
  # The plan CLI on the shipped worlds and on bad input.
  catkin_add_nosetests(test/test_plan_cli.py DEPENDENCIES ${PROJECT_NAME}_plan)
  # The nodelet in a real manager under a real master.
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_planner_rostest test/planner.test test/planner_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_planner_rostest ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_planner_rostest ${PROJECT_NAME}_nodelet)
  # The same binary, the planner watching obstacle detection's reports.
  add_rostest(test/planner_detection.test DEPENDENCIES ${PROJECT_NAME}_planner_rostest)
  # Obstacle detection in a real manager: tf at the scans' stamps, bad scans.
  add_rostest(test/obstacle_detector.test DEPENDENCIES ${PROJECT_NAME}_nodelet)
endif()

# Google Benchmark: built with the default target, never run by CI.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/planner_benchmark.cpp)
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
  add_executable(${PROJECT_NAME}_detector_benchmark benchmark/detector_benchmark.cpp)
  target_link_libraries(${PROJECT_NAME}_detector_benchmark ${PROJECT_NAME} benchmark::benchmark)
  # Installed too, so that they can be run on the robot PC itself.
  install(TARGETS ${PROJECT_NAME}_benchmark ${PROJECT_NAME}_detector_benchmark
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
