cmake_minimum_required(VERSION 3.10)
project(nav_ros_util)

find_package(catkin REQUIRED COMPONENTS geometry_msgs nodelet roscpp xmlrpcpp)

catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS geometry_msgs nodelet roscpp xmlrpcpp)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # No master: the loader on a dictionary.
  catkin_add_gtest(${PROJECT_NAME}_param_loader_test test/param_loader_test.cpp)
  target_include_directories(${PROJECT_NAME}_param_loader_test PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_param_loader_test ${catkin_LIBRARIES} GTest::gtest_main)
  # The loader on a real parameter server.
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_params_test test/params.test test/params_test.cpp)
  target_include_directories(${PROJECT_NAME}_params_test PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_params_test ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
endif()
