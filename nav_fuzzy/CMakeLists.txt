cmake_minimum_required(VERSION 3.10)
project(nav_fuzzy)

set(CATKIN_DEPS
  diagnostic_updater geometry_msgs nav_msgs nav_ros_util nav_stack_msgs nav_tangent nav_world
  nodelet pluginlib roscpp)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED fuzzylite)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${FUZZYLITE_INCLUDE_DIRS})
set(DEFAULT_FLL "${CMAKE_CURRENT_SOURCE_DIR}/fll/paper_controller.fll")

# ROS-free core: the FLL engine (fuzzylite), the look-up table, the controller.
add_library(${PROJECT_NAME}
  src/controller.cpp
  src/fuzzy_engine.cpp
  src/lookup_table.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
# nav_tangent: the speed profile along the plan (time_limit.h).
target_link_libraries(${PROJECT_NAME} ${nav_tangent_LIBRARIES} ${FUZZYLITE_LIBRARIES})

# rosrun nav_fuzzy table [--fll F] --csv
add_executable(${PROJECT_NAME}_table src/table_main.cpp)
set_target_properties(${PROJECT_NAME}_table PROPERTIES OUTPUT_NAME table)
target_compile_definitions(${PROJECT_NAME}_table PRIVATE NAV_FUZZY_DEFAULT_FLL="${DEFAULT_FLL}")
target_link_libraries(${PROJECT_NAME}_table ${PROJECT_NAME})

# ROS wrapper: the nodelet (src/ros/ is the only place that includes ROS headers).
add_library(${PROJECT_NAME}_nodelet
  src/ros/controller_nodelet.cpp
  src/ros/controller_ros.cpp
  src/ros/conversions.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_table
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config fll launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  set(ARTIFACT_DIR "${CMAKE_BINARY_DIR}/artifacts/${PROJECT_NAME}")
  file(MAKE_DIRECTORY ${ARTIFACT_DIR})
  foreach(name fuzzy_engine lookup_table controller)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_include_directories(${PROJECT_NAME}_${name}_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} ${OpenCV_LIBS} GTest::gtest_main)
    target_compile_definitions(${PROJECT_NAME}_${name}_test PRIVATE
      NAV_FUZZY_FLL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fll" NAV_FUZZY_ARTIFACT_DIR="${ARTIFACT_DIR}")
  endforeach()
  # The controller's tests, in two files (controller_test_support.h between them).
  target_sources(${PROJECT_NAME}_controller_test PRIVATE test/controller_track_test.cpp)
  catkin_add_nosetests(test/test_table_cli.py DEPENDENCIES ${PROJECT_NAME}_table)
  catkin_add_gtest(${PROJECT_NAME}_conversions_test test/conversions_test.cpp src/ros/conversions.cpp)
  target_link_libraries(${PROJECT_NAME}_conversions_test ${PROJECT_NAME} ${catkin_LIBRARIES} GTest::gtest_main)
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_controller_rostest test/controller.test test/controller_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_controller_rostest ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_controller_rostest ${PROJECT_NAME}_nodelet)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/table_benchmark.cpp)
  target_compile_definitions(${PROJECT_NAME}_benchmark PRIVATE NAV_FUZZY_DEFAULT_FLL="${DEFAULT_FLL}")
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
  install(TARGETS ${PROJECT_NAME}_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
