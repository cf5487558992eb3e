cmake_minimum_required(VERSION 3.10)
project(nav_world)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  DEPENDS EIGEN3 YAML_CPP
)

include_directories(include SYSTEM ${EIGEN3_INCLUDE_DIRS})

add_library(${PROJECT_NAME} src/world.cpp)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} PUBLIC ${YAML_CPP_LIBRARIES})

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/world_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    NAV_WORLD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds")
  catkin_add_gtest(${PROJECT_NAME}_common_test test/common_test.cpp)
  target_link_libraries(${PROJECT_NAME}_common_test GTest::gtest_main)
endif()
