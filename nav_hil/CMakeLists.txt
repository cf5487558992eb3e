cmake_minimum_required(VERSION 3.10)
project(nav_hil C CXX)

# Workstation side: the device emulators (the motor/sonar microcontroller on LCM, the SICK
# NAV200 / NAV350 / LMS291 on pseudo-terminals), the hardware-in-the-loop link to nav_sim,
# and the drivers' tests against them. Nothing on the robot side depends on this package.
set(CATKIN_DEPS nav_drivers nav_msgs nav_ros_util nav_sim nav_stack_msgs nav_world nodelet
  pluginlib roscpp sensor_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# LCM ships no CMake config (../shared/ROS_ON_DEBIAN.md, item 3).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)

catkin_package(CATKIN_DEPENDS ${CATKIN_DEPS})

include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS})

# ---- The nav_lcm types in C (the microcontroller's side), from nav_drivers' .lcm files ---
set(LCM_TYPES mcu_status_t motor_command_t sim_wheels_t sonar_ranges_t wheel_encoders_t)
set(LCM_C_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_c)
set(lcm_sources "")
set(lcm_c_sources "")
foreach(type ${LCM_TYPES})
  list(APPEND lcm_sources ${nav_drivers_DIR}/../lcm/${type}.lcm)
  list(APPEND lcm_c_sources ${LCM_C_DIR}/nav_lcm_${type}.c)
endforeach()
add_custom_command(
  OUTPUT ${lcm_c_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCM_C_DIR}
  COMMAND ${LCM_GEN_EXECUTABLE} -c --c-cpath ${LCM_C_DIR} --c-hpath ${LCM_C_DIR} ${lcm_sources}
  DEPENDS ${lcm_sources}
  COMMENT "lcm-gen: nav_lcm types for C")
# Generated code: not held to our warnings.
add_library(${PROJECT_NAME}_lcm_c STATIC ${lcm_c_sources})
set_target_properties(${PROJECT_NAME}_lcm_c PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(${PROJECT_NAME}_lcm_c PRIVATE -w)
#catkin_lint: ignore_once missing_directory external_interface_path
target_include_directories(${PROJECT_NAME}_lcm_c SYSTEM PUBLIC ${LCM_C_DIR})

# ---- nav_hil's own LCM type in C++ (the simulator's truth for closed-loop emulation) ------
set(LCM_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_cpp)
set(sim_truth_hpp ${LCM_CPP_DIR}/${PROJECT_NAME}_lcm/sim_truth_t.hpp)
add_custom_command(
  OUTPUT ${sim_truth_hpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCM_CPP_DIR}
  COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-hpath ${LCM_CPP_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/lcm/sim_truth_t.lcm
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcm/sim_truth_t.lcm
  COMMENT "lcm-gen: the simulator truth type for C++")
add_custom_target(${PROJECT_NAME}_lcm_cpp_gen DEPENDS ${sim_truth_hpp})

# The microcontroller's logic in C (firmware side), and the emulator program around it.
add_library(${PROJECT_NAME}_mcu_model STATIC emulator/mcu_model.c)
target_link_libraries(${PROJECT_NAME}_mcu_model ${PROJECT_NAME}_lcm_c m)
add_executable(mcu_emulator emulator/mcu_emulator.c)
target_link_libraries(mcu_emulator ${PROJECT_NAME}_mcu_model ${PROJECT_NAME}_lcm_c
  ${LCM_LIBRARIES} m)

# The NAV200 / NAV350 / LMS291 emulator on a pseudo-terminal, fed by nav_sim's simulator:
# its parts (command line, pty, faults, the three device loops) and the program around them.
add_library(${PROJECT_NAME}_sick_emulator_parts STATIC
  emulator/device_loop.cpp
  emulator/emulator_options.cpp
  emulator/fault_injector.cpp
  emulator/lms291_device.cpp
  emulator/nav200_device.cpp
  emulator/nav350_device.cpp
  emulator/pseudo_terminal.cpp
  emulator/sim_motion.cpp
  emulator/truth_feed.cpp
)
#catkin_lint: ignore_once missing_directory external_interface_path
target_include_directories(${PROJECT_NAME}_sick_emulator_parts SYSTEM PUBLIC ${LCM_CPP_DIR})
target_link_libraries(${PROJECT_NAME}_sick_emulator_parts ${catkin_LIBRARIES} ${LCM_LIBRARIES}
  util)
add_dependencies(${PROJECT_NAME}_sick_emulator_parts ${catkin_EXPORTED_TARGETS}
  ${PROJECT_NAME}_lcm_cpp_gen)
add_executable(sick_emulator emulator/sick_emulator.cpp)
target_link_libraries(sick_emulator ${PROJECT_NAME}_sick_emulator_parts ${catkin_LIBRARIES})
add_dependencies(sick_emulator ${catkin_EXPORTED_TARGETS})

# The hardware-in-the-loop link (SimLinkNodelet).
add_library(${PROJECT_NAME}_nodelet src/ros/sim_link_nodelet.cpp src/ros/sim_link_ros.cpp)
#catkin_lint: ignore_once missing_directory
target_include_directories(${PROJECT_NAME}_nodelet SYSTEM PRIVATE ${LCM_CPP_DIR})
target_link_libraries(${PROJECT_NAME}_nodelet ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_lcm_cpp_gen)

install(TARGETS mcu_emulator ${PROJECT_NAME}_nodelet sick_emulator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS test/serial_driver_check.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/footprint DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_mcu_model_test test/mcu_model_test.cpp)
  target_include_directories(${PROJECT_NAME}_mcu_model_test PRIVATE emulator)
  target_link_libraries(${PROJECT_NAME}_mcu_model_test ${PROJECT_NAME}_mcu_model
    ${catkin_LIBRARIES} GTest::gtest_main)
  # The emulators against the golden telegrams of nav_drivers' tests (a test header of
  # that package: found through its source prefix, which a workspace build always has).
  find_path(NAV_GOLDEN_TELEGRAMS_DIR golden_telegrams.h
    PATHS "${nav_drivers_SOURCE_PREFIX}/test" NO_DEFAULT_PATH)
  if(NOT NAV_GOLDEN_TELEGRAMS_DIR)
    message(FATAL_ERROR "${PROJECT_NAME}'s tests need nav_drivers' sources "
      "(test/golden_telegrams.h): build nav_drivers in the same workspace")
  endif()
  catkin_add_gtest(${PROJECT_NAME}_device_telegrams_test test/device_telegrams_test.cpp)
  target_include_directories(${PROJECT_NAME}_device_telegrams_test PRIVATE emulator
    ${NAV_GOLDEN_TELEGRAMS_DIR})
  target_link_libraries(${PROJECT_NAME}_device_telegrams_test ${PROJECT_NAME}_sick_emulator_parts
    ${catkin_LIBRARIES} GTest::gtest_main)
  # The serial drivers against the emulators over pseudo-terminals, with faults.
  find_package(rostest REQUIRED)
  foreach(name nav200_driver lms291_driver nav350_driver)
    add_rostest(test/${name}.test DEPENDENCIES sick_emulator)
  endforeach()
  # A recorded run through bag_to_recording, the emulators and the drivers.
  add_rostest(test/recording_replay.test DEPENDENCIES sick_emulator)
  # robot.launch, unchanged, on the emulated devices in both NAV200 modes (a private
  # network namespace and a master of its own each).
  catkin_add_nosetests(test/test_robot_launch.py TIMEOUT 600
    DEPENDENCIES ${PROJECT_NAME}_nodelet mcu_emulator sick_emulator)
  # robot.launch closed loop on the emulators: Fig. 9 in both NAV200 modes and Fig. 8, each a
  # real-time run_scenario in a network namespace of its own, judged on its metrics. Real
  # time on two cores: alone, as test_hil.py.
  catkin_add_nosetests(test/test_robot_emulated.py TIMEOUT 900
    DEPENDENCIES ${PROJECT_NAME}_nodelet mcu_emulator sick_emulator)
  set_tests_properties(_ctest_${PROJECT_NAME}_nosetests_test.test_robot_emulated.py
    PROPERTIES RUN_SERIAL TRUE)
  # The footprint tool on a 5 s window of robot_emulated.launch (a network namespace of its own).
  catkin_add_nosetests(test/test_footprint.py TIMEOUT 300
    DEPENDENCIES ${PROJECT_NAME}_nodelet mcu_emulator sick_emulator)
  # Cross-process tests over real LCM UDP, each in a private network namespace.
  catkin_add_nosetests(test/test_hil.py TIMEOUT 900
    DEPENDENCIES ${PROJECT_NAME}_nodelet mcu_emulator)
  # Real time on two cores: alone, or the tests beside it (the serial-driver rostests among
  # them) slow the control loop (a Fig. 8 run that never settled within 2 cm of the goal,
  # once in six CI runs).
  set_tests_properties(_ctest_${PROJECT_NAME}_nosetests_test.test_hil.py PROPERTIES RUN_SERIAL TRUE)
endif()
