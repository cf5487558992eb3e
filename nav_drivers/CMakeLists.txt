cmake_minimum_required(VERSION 3.10)
project(nav_drivers C CXX)

set(CATKIN_DEPS
  diagnostic_updater geometry_msgs nav_msgs nav_ros_util nav_sim nav_stack_msgs nav_world
  nodelet pluginlib roscpp sensor_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# LCM ships no CMake config (../shared/ROS_ON_DEBIAN.md, item 3).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)

# ---- LCM types: lcm-gen at build time, C++ for the bridge and C for the firmware side ---
set(LCM_TYPES mcu_status_t motor_command_t sim_wheels_t sonar_ranges_t wheel_encoders_t)
# C++ headers in the devel space, package-specific: #include <nav_drivers/nav_lcm/...hpp>.
set(LCM_CPP_ROOT ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
set(LCM_CPP_DIR ${LCM_CPP_ROOT}/${PROJECT_NAME})
set(LCM_C_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_c)
set(lcm_sources "")
set(lcm_cpp_headers "")
set(lcm_c_sources "")
foreach(type ${LCM_TYPES})
  list(APPEND lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${type}.lcm)
  list(APPEND lcm_cpp_headers ${LCM_CPP_DIR}/nav_lcm/${type}.hpp)
  list(APPEND lcm_c_sources ${LCM_C_DIR}/nav_lcm_${type}.c)
endforeach()
add_custom_command(
  OUTPUT ${lcm_cpp_headers} ${lcm_c_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCM_CPP_DIR} ${LCM_C_DIR}
  COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-hpath ${LCM_CPP_DIR} ${lcm_sources}
  COMMAND ${LCM_GEN_EXECUTABLE} -c --c-cpath ${LCM_C_DIR} --c-hpath ${LCM_C_DIR}
          ${lcm_sources}
  DEPENDS ${lcm_sources}
  COMMENT "lcm-gen: nav_lcm types for C++ and C")
add_custom_target(${PROJECT_NAME}_lcm_gen DEPENDS ${lcm_cpp_headers} ${lcm_c_sources})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

# Generated code lives in the devel space and the build folder, outside the package.
#catkin_lint: ignore_once external_directory
include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS} ${LCM_CPP_ROOT})

# The generated C types (the emulator's side). Generated code: not held to our warnings.
add_library(${PROJECT_NAME}_lcm_c STATIC ${lcm_c_sources})
set_target_properties(${PROJECT_NAME}_lcm_c PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(${PROJECT_NAME}_lcm_c PRIVATE -w)
#catkin_lint: ignore_once missing_directory external_interface_path
target_include_directories(${PROJECT_NAME}_lcm_c SYSTEM PUBLIC ${LCM_C_DIR})
add_dependencies(${PROJECT_NAME}_lcm_c ${PROJECT_NAME}_lcm_gen)

# ROS-free core: packets and translators, odometry, wheel control, the bridge logic, the
# NAV200 and LMS2xx serial protocols (their libFuzzer targets: scripts/fuzz.sh).
add_library(${PROJECT_NAME}
  src/base_bridge.cpp
  src/encoder_odometry.cpp
  src/latency_stats.cpp
  src/lcm_packets.cpp
  src/lms2xx_protocol.cpp
  src/nav200_protocol.cpp
  src/nav350_protocol.cpp
  src/recording.cpp
  src/serial_port.cpp
  src/wheel_controller.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${LCM_LIBRARIES})
add_dependencies(${PROJECT_NAME} ${PROJECT_NAME}_lcm_gen)

# The microcontroller's logic in C (firmware side), and the emulator program around it.
add_library(${PROJECT_NAME}_mcu_model STATIC emulator/mcu_model.c)
target_link_libraries(${PROJECT_NAME}_mcu_model ${PROJECT_NAME}_lcm_c m)
add_executable(mcu_emulator emulator/mcu_emulator.c)
target_link_libraries(mcu_emulator ${PROJECT_NAME}_mcu_model ${PROJECT_NAME}_lcm_c
  ${LCM_LIBRARIES} m)

# The NAV200 / LMS291 emulator on a pseudo-terminal, fed by nav_sim's simulator.
add_executable(sick_emulator emulator/sick_emulator.cpp)
target_link_libraries(sick_emulator ${PROJECT_NAME} ${nav_sim_LIBRARIES} ${nav_world_LIBRARIES}
  util)

# ROS side: the bridge, the hardware-in-the-loop link and the serial driver nodelets.
add_library(${PROJECT_NAME}_nodelet
  src/ros/conversions.cpp
  src/ros/lcm_bridge_nodelet.cpp
  src/ros/lcm_bridge_ros.cpp
  src/ros/lms291_driver_nodelet.cpp
  src/ros/lms291_driver_ros.cpp
  src/ros/nav200_driver_nodelet.cpp
  src/ros/nav200_driver_ros.cpp
  src/ros/sim_link_nodelet.cpp
  src/ros/sim_link_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES}
  ${LCM_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

install(TARGETS mcu_emulator ${PROJECT_NAME} ${PROJECT_NAME}_lcm_c ${PROJECT_NAME}_mcu_model
                ${PROJECT_NAME}_nodelet sick_emulator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
#catkin_lint: ignore_once external_file
install(FILES ${lcm_cpp_headers} DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}/nav_lcm)
install(DIRECTORY config launch lcm DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/bag_to_recording scripts/lcm_logger test/serial_driver_check.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name base_bridge encoder_odometry latency_stats lcm_packets lms2xx_protocol
      nav200_protocol nav350_protocol recording wheel_controller)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
  endforeach()
  catkin_add_gtest(${PROJECT_NAME}_mcu_model_test test/mcu_model_test.cpp)
  target_include_directories(${PROJECT_NAME}_mcu_model_test PRIVATE emulator)
  target_link_libraries(${PROJECT_NAME}_mcu_model_test ${PROJECT_NAME}_mcu_model
    ${PROJECT_NAME} GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_lcm_memq_test test/lcm_memq_test.cpp)
  target_link_libraries(${PROJECT_NAME}_lcm_memq_test ${PROJECT_NAME} GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_conversions_test test/conversions_test.cpp
    src/ros/conversions.cpp)
  target_include_directories(${PROJECT_NAME}_conversions_test PRIVATE src/ros)
  target_link_libraries(${PROJECT_NAME}_conversions_test ${PROJECT_NAME} ${catkin_LIBRARIES}
    GTest::gtest_main)
  add_dependencies(${PROJECT_NAME}_conversions_test ${catkin_EXPORTED_TARGETS})
  # The serial drivers against the emulators over pseudo-terminals, with faults.
  find_package(rostest REQUIRED)
  add_rostest(test/nav200_driver.test DEPENDENCIES ${PROJECT_NAME}_nodelet sick_emulator)
  add_rostest(test/lms291_driver.test DEPENDENCIES ${PROJECT_NAME}_nodelet sick_emulator)
  add_rostest(test/nav350_driver.test DEPENDENCIES ${PROJECT_NAME}_nodelet sick_emulator)
  # A recorded run through bag_to_recording, the emulators and the drivers.
  add_rostest(test/recording_replay.test DEPENDENCIES ${PROJECT_NAME}_nodelet sick_emulator)
  # Cross-process tests over real LCM UDP, each in a private network namespace.
  catkin_add_nosetests(test/test_hil.py TIMEOUT 900
    DEPENDENCIES ${PROJECT_NAME}_nodelet mcu_emulator)
  # Real time on two cores: alone, or the tests beside it (this session's serial-driver
  # rostests among them) slow the control loop (a Fig. 8 run that never settled within
  # 2 cm of the goal, once in six CI runs).
  set_tests_properties(_ctest_${PROJECT_NAME}_nosetests_test.test_hil.py PROPERTIES RUN_SERIAL TRUE)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_benchmark benchmark/bridge_benchmark.cpp)
  target_link_libraries(${PROJECT_NAME}_benchmark ${PROJECT_NAME} benchmark::benchmark)
  install(TARGETS ${PROJECT_NAME}_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
