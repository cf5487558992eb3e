cmake_minimum_required(VERSION 3.10)
project(nav_ros_util)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs diagnostic_updater geometry_msgs nodelet roscpp xmlrpcpp)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater geometry_msgs nodelet roscpp xmlrpcpp
  DEPENDS YAML_CPP
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

# Parameter files read without a master (ros/param_file.h); the rest is header-only.
add_library(${PROJECT_NAME} src/ros/param_file.cpp)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${catkin_LIBRARIES} ${YAML_CPP_LIBRARIES})

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/check_network DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # No master: the loader on a dictionary, and parameter files.
  foreach(name param_loader param_file)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
  # With a master (one rostest, one process): the loader on a real parameter server, and
  # the diagnostics queue.
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_with_master_test test/with_master.test
                    test/params_test.cpp test/diagnostics_test.cpp)
  target_link_libraries(${PROJECT_NAME}_with_master_test ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  # check_network between two network namespaces of its own (a robot with a master, a
  # workstation; documentation addresses, no default route).
  catkin_add_nosetests(test/test_check_network.py TIMEOUT 300)
endif()
