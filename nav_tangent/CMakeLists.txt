cmake_minimum_required(VERSION 3.10)
project(nav_tangent)

find_package(catkin REQUIRED COMPONENTS nav_world)
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS nav_world
  DEPENDS EIGEN3
)

# ROS-free core: geometry, exact and paper planners, replanning, JSON.
add_library(${PROJECT_NAME}
  src/geometry.cpp
  src/path.cpp
  src/exact_planner.cpp
  src/paper_planner.cpp
  src/planner.cpp
  src/replanner.cpp
  src/json.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_include_directories(${PROJECT_NAME} PUBLIC include ${EIGEN3_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME} SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME} PUBLIC ${catkin_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)

# rosrun nav_tangent plan --world W.yaml [--method exact|paper]
add_executable(${PROJECT_NAME}_plan src/plan_main.cpp)
set_target_properties(${PROJECT_NAME}_plan PROPERTIES OUTPUT_NAME plan)
target_link_libraries(${PROJECT_NAME}_plan ${PROJECT_NAME})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_plan
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name geometry planner replanner)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
endif()

# Google Benchmark: built with the default target, never run by CI.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/planner_benchmark.cpp)
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
endif()
