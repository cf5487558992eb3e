cmake_minimum_required(VERSION 3.10)
project(nav_kalman)

set(CATKIN_DEPS
  diagnostic_updater geometry_msgs nav_msgs nav_ros_util nav_stack_msgs nav_world nodelet
  pluginlib rosbag roscpp roslib sensor_msgs tf2 tf2_geometry_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_survey_report
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: the EKF, triangulation, the time-ordered localizer.
add_library(${PROJECT_NAME}
  src/constellation.cpp
  src/ekf.cpp
  src/localizer.cpp
  src/localizer_recovery.cpp
  src/map_health.cpp
  src/survey.cpp
  src/survey_model.cpp
  src/triangulation.cpp
  src/world_options.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${nav_world_LIBRARIES})

# The survey's outputs (ROS-free, no OpenCV): the surveyed world file and the JSON report
# (nav_sim's render_survey draws the PNG from it).
add_library(${PROJECT_NAME}_survey_report src/survey_report.cpp)
target_link_libraries(${PROJECT_NAME}_survey_report ${PROJECT_NAME})

# ROS side: the pipeline the nodelet and localize_bag share, the nodelet, the bag tool.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/pipeline.cpp
)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_library(${PROJECT_NAME}_nodelet
  src/ros/localizer_nodelet.cpp
  src/ros/localizer_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(${PROJECT_NAME}_localize_bag src/ros/localize_bag_main.cpp)
set_target_properties(${PROJECT_NAME}_localize_bag PROPERTIES OUTPUT_NAME localize_bag)
target_link_libraries(${PROJECT_NAME}_localize_bag ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(${PROJECT_NAME}_survey_reflectors src/ros/survey_reflectors_main.cpp)
set_target_properties(${PROJECT_NAME}_survey_reflectors PROPERTIES OUTPUT_NAME survey_reflectors)
target_link_libraries(${PROJECT_NAME}_survey_reflectors ${PROJECT_NAME}_ros ${PROJECT_NAME}_survey_report
  ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_localize_bag ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros
  ${PROJECT_NAME}_survey_reflectors ${PROJECT_NAME}_survey_report
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name constellation ekf triangulation localizer localizer_global map_health)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
  catkin_add_gtest(${PROJECT_NAME}_survey_test test/survey_test.cpp)
  target_link_libraries(${PROJECT_NAME}_survey_test ${PROJECT_NAME}_survey_report GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_conversions_test test/conversions_test.cpp)
  target_link_libraries(${PROJECT_NAME}_conversions_test ${PROJECT_NAME}_ros GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_conversions_test PRIVATE
    NAV_WORLD_DIR="${nav_world_SOURCE_PREFIX}/worlds")
  # The nodelet's parameters from a dictionary, and localize_bag run on a bag it writes
  # (no master for either).
  foreach(name load_options localize_bag)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME}_ros GTest::gtest_main)
    target_compile_definitions(${PROJECT_NAME}_${name}_test PRIVATE
      NAV_WORLD_DIR="${nav_world_SOURCE_PREFIX}/worlds"
      NAV_KALMAN_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/localizer.yaml"
      LOCALIZE_BAG="$<TARGET_FILE:${PROJECT_NAME}_localize_bag>")
  endforeach()
  add_dependencies(${PROJECT_NAME}_localize_bag_test ${PROJECT_NAME}_localize_bag)
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_localizer_rostest test/localizer.test test/localizer_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_localizer_rostest ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_localizer_rostest ${PROJECT_NAME}_nodelet)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/localizer_benchmark.cpp)
  target_include_directories(${PROJECT_NAME}_benchmark PRIVATE test)
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
  install(TARGETS ${PROJECT_NAME}_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
