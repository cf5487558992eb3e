cmake_minimum_required(VERSION 3.10)
project(nav_sim)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roscpp REQUIRED)
  find_package(nodelet REQUIRED)
  # Harness: a real master (rostest, own port) and a real nodelet manager.
  add_rostest_gtest(${PROJECT_NAME}_manager_test test/manager.test test/manager_test.cpp)
  target_include_directories(${PROJECT_NAME}_manager_test PRIVATE
    ${roscpp_INCLUDE_DIRS} ${nodelet_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_manager_test ${roscpp_LIBRARIES} ${GTEST_LIBRARIES})
endif()
