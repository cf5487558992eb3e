cmake_minimum_required(VERSION 3.10)
project(nav_drivers C CXX)

set(CATKIN_DEPS
  diagnostic_updater geometry_msgs nav_msgs nav_ros_util nav_stack_msgs nav_world
  nodelet pluginlib roscpp sensor_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# LCM ships no CMake config (../shared/ROS_ON_DEBIAN.md, item 3).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)

# ---- LCM types: lcm-gen at build time, C++ for the bridge ---------------------------------
# The .lcm files are also copied into the devel space's share/nav_drivers/lcm (and
# installed there): nav_hil generates the C side (the microcontroller emulator) from them.
set(LCM_TYPES mcu_status_t motor_command_t sim_wheels_t sonar_ranges_t wheel_encoders_t)
# C++ headers in the devel space, package-specific: #include <nav_drivers/nav_lcm/...hpp>.
set(LCM_CPP_ROOT ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
set(LCM_CPP_DIR ${LCM_CPP_ROOT}/${PROJECT_NAME})
set(lcm_sources "")
set(lcm_cpp_headers "")
foreach(type ${LCM_TYPES})
  list(APPEND lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${type}.lcm)
  list(APPEND lcm_cpp_headers ${LCM_CPP_DIR}/nav_lcm/${type}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${lcm_cpp_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCM_CPP_DIR}
  COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-hpath ${LCM_CPP_DIR} ${lcm_sources}
  DEPENDS ${lcm_sources}
  COMMENT "lcm-gen: nav_lcm types for C++")
add_custom_target(${PROJECT_NAME}_lcm_gen DEPENDS ${lcm_cpp_headers})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${CATKIN_DEPS}
)
# The .lcm files in the devel space too, where nav_hil finds them (as in the install space).
file(COPY lcm DESTINATION ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION})

# Generated code lives in the devel space and the build folder, outside the package.
#catkin_lint: ignore_once external_directory
include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS} ${LCM_CPP_ROOT})

# ROS-free core: packets and translators, odometry, wheel control, the bridge logic, the
# NAV200, NAV350 and LMS2xx serial protocols (their libFuzzer targets: scripts/fuzz.sh),
# the NAV200 and NAV350 sessions over a byte port.
add_library(${PROJECT_NAME}
  src/base_bridge.cpp
  src/device_clock.cpp
  src/device_session.cpp
  src/encoder_odometry.cpp
  src/latency_stats.cpp
  src/lcm_packets.cpp
  src/lms2xx_protocol.cpp
  src/nav200_protocol.cpp
  src/nav200_session.cpp
  src/nav350_protocol.cpp
  src/nav350_session.cpp
  src/recording.cpp
  src/serial_port.cpp
  src/wheel_controller.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${nav_world_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(${PROJECT_NAME} ${PROJECT_NAME}_lcm_gen)

# The base's and the NAV200's outputs as ROS messages, for the bridge, the NAV200 driver
# and the simulator (include/nav_drivers/ros/conversions.h).
add_library(${PROJECT_NAME}_ros src/ros/conversions.cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_lcm_gen)

# ROS side: the bridge and the serial driver nodelets. (The device emulators and the
# hardware-in-the-loop link are nav_hil's, on the workstation side.)
add_library(${PROJECT_NAME}_nodelet
  src/ros/lcm_bridge_nodelet.cpp
  src/ros/lcm_bridge_ros.cpp
  src/ros/lms291_driver_nodelet.cpp
  src/ros/lms291_driver_ros.cpp
  src/ros/nav200_driver_nodelet.cpp
  src/ros/nav200_driver_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${PROJECT_NAME}
  ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
#catkin_lint: ignore_once external_file
install(FILES ${lcm_cpp_headers} DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}/nav_lcm)
install(DIRECTORY config launch lcm DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/bag_to_recording scripts/lcm_logger
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name base_bridge device_clock encoder_odometry latency_stats lcm_packets lms2xx_protocol
      nav200_protocol nav200_session nav350_protocol nav350_session recording wheel_controller)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
  catkin_add_gtest(${PROJECT_NAME}_lcm_memq_test test/lcm_memq_test.cpp)
  target_link_libraries(${PROJECT_NAME}_lcm_memq_test ${PROJECT_NAME} GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_conversions_test test/conversions_test.cpp)
  target_link_libraries(${PROJECT_NAME}_conversions_test ${PROJECT_NAME}_ros ${catkin_LIBRARIES}
    GTest::gtest_main)
  add_dependencies(${PROJECT_NAME}_conversions_test ${catkin_EXPORTED_TARGETS})
  # The drivers against the device emulators (pseudo-terminals, LCM): nav_hil's tests.
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/bridge_benchmark.cpp)
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
  install(TARGETS ${PROJECT_NAME}_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
