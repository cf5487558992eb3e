cmake_minimum_required(VERSION 3.10)
project(nav_stack_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

add_message_files(
  FILES
  CircleObstacle.msg
  CircleObstacleArray.msg
  ReflectorScan.msg
  WheelSpeeds.msg
)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(roscpp REQUIRED)
  # C++: serialize and deserialize every message, no master.
  catkin_add_gtest(${PROJECT_NAME}_serialization_test test/serialization_test.cpp)
  if(TARGET ${PROJECT_NAME}_serialization_test)
    target_include_directories(${PROJECT_NAME}_serialization_test PRIVATE
      ${catkin_INCLUDE_DIRS} ${roscpp_INCLUDE_DIRS})
    target_link_libraries(${PROJECT_NAME}_serialization_test ${roscpp_LIBRARIES} GTest::gtest_main)
    add_dependencies(${PROJECT_NAME}_serialization_test ${PROJECT_NAME}_generate_messages_cpp)
  endif()
  # Python: the generated classes import and round-trip through serialization.
  catkin_add_nosetests(test/test_roundtrip.py
    DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
endif()
