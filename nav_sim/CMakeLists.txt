cmake_minimum_required(VERSION 3.10)
project(nav_sim)

set(CATKIN_DEPS
  geometry_msgs nav_drivers nav_msgs nav_ros_util nav_stack_msgs nav_tangent nav_world nodelet
  pluginlib roscpp rosgraph_msgs sensor_msgs std_msgs tf2_ros visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3 OpenCV
)

include_directories(include SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: the simulator, scenario metrics, off-screen images.
add_library(${PROJECT_NAME}
  src/message_sequence.cpp
  src/metrics.cpp
  src/render.cpp
  src/scenario_judge.cpp
  src/simulator.cpp
  src/soak.cpp
  src/wheel_history.cpp
)
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_link_libraries(${PROJECT_NAME} ${nav_tangent_LIBRARIES} ${nav_world_LIBRARIES} ${OpenCV_LIBS})

# ROS side: the simulator nodelet and the scenario monitor.
add_library(${PROJECT_NAME}_nodelet
  src/ros/simulator_nodelet.cpp
  src/ros/simulator_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

foreach(monitor scenario_monitor soak_monitor)
  add_executable(${monitor} src/ros/${monitor}.cpp)
  target_link_libraries(${monitor} ${PROJECT_NAME} ${catkin_LIBRARIES})
  add_dependencies(${monitor} ${catkin_EXPORTED_TARGETS})
endforeach()

# The localization evaluation (ROS-free): simulator + nav_kalman's core, many seeds.
# Global localization (start-up without a pose, jumps, kidnaps) in its own library, for
# evaluate_localization --global and its test.
find_package(nav_kalman REQUIRED)
add_library(${PROJECT_NAME}_localization_eval src/global_localization_eval.cpp)
target_include_directories(${PROJECT_NAME}_localization_eval SYSTEM PRIVATE ${nav_kalman_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_localization_eval ${PROJECT_NAME} ${nav_kalman_LIBRARIES})
add_executable(evaluate_localization src/evaluate_localization.cpp)
target_include_directories(evaluate_localization SYSTEM PRIVATE ${nav_kalman_INCLUDE_DIRS})
target_link_libraries(evaluate_localization ${PROJECT_NAME}_localization_eval)
# The reflector survey's PNG report, from its JSON (the robot side has no OpenCV).
add_executable(render_survey src/render_survey.cpp)
target_include_directories(render_survey SYSTEM PRIVATE ${nav_kalman_INCLUDE_DIRS})
target_link_libraries(render_survey ${nav_kalman_LIBRARIES} ${OpenCV_LIBS})
# The reflector survey's evaluation against the simulator's true map, many seeds.
add_executable(survey_eval src/survey_eval.cpp)
target_include_directories(survey_eval SYSTEM PRIVATE ${nav_kalman_INCLUDE_DIRS})
target_link_libraries(survey_eval ${PROJECT_NAME} ${nav_kalman_LIBRARIES})

catkin_install_python(PROGRAMS scripts/run_scenario scripts/replay_run scripts/odom_tf_relay
  scripts/random_routes DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/evaluate_localization.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS evaluate_localization ${PROJECT_NAME} ${PROJECT_NAME}_localization_eval ${PROJECT_NAME}_nodelet render_survey scenario_monitor soak_monitor survey_eval
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Harness: a real master (rostest, own port) and a real nodelet manager.
  add_rostest_gtest(${PROJECT_NAME}_manager_test test/manager.test test/manager_test.cpp)
  target_link_libraries(${PROJECT_NAME}_manager_test ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  foreach(name simulator metrics message_sequence scenario_judge soak wheel_history)
    catkin_add_gtest(${PROJECT_NAME}_${name}_test test/${name}_test.cpp)
    target_link_libraries(${PROJECT_NAME}_${name}_test ${PROJECT_NAME} GTest::gtest_main)
    target_compile_definitions(${PROJECT_NAME}_${name}_test PRIVATE
      NAV_WORLD_DIR="${nav_world_SOURCE_PREFIX}/worlds" NAV_SIM_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/artifacts/${PROJECT_NAME}")
  endforeach()
  catkin_add_gtest(${PROJECT_NAME}_global_localization_test test/global_localization_test.cpp)
  target_link_libraries(${PROJECT_NAME}_global_localization_test
    ${PROJECT_NAME}_localization_eval GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_global_localization_test PRIVATE
    NAV_WORLD_DIR="${nav_world_SOURCE_PREFIX}/worlds")
  # The localizer's map health on the simulator: a reflector moved, removed, unmapped.
  catkin_add_gtest(${PROJECT_NAME}_map_health_test test/map_health_test.cpp)
  target_include_directories(${PROJECT_NAME}_map_health_test SYSTEM PRIVATE ${nav_kalman_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_map_health_test ${PROJECT_NAME} ${nav_kalman_LIBRARIES}
    GTest::gtest_main)
  target_compile_definitions(${PROJECT_NAME}_map_health_test PRIVATE
    NAV_WORLD_DIR="${nav_world_SOURCE_PREFIX}/worlds")
  # The 10-seed x 300 s evaluation nav_kalman's README quotes, in full (about 10 s).
  catkin_add_nosetests(test/test_evaluate_localization.py DEPENDENCIES evaluate_localization
    TIMEOUT 600)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/artifacts/${PROJECT_NAME})
  # The paper's scenarios end to end through run_scenario (real master, all nodelets).
  catkin_add_nosetests(test/test_scenarios.py
    DEPENDENCIES ${PROJECT_NAME}_nodelet scenario_monitor TIMEOUT 1500)
  # run_scenario's exit codes: a killed manager named within 5 s, a run out of time.
  catkin_add_nosetests(test/test_run_scenario.py
    DEPENDENCIES ${PROJECT_NAME}_nodelet scenario_monitor TIMEOUT 600)
  # A recorded run replayed through localizer, detector, planner and controller.
  catkin_add_nosetests(test/test_replay_run.py DEPENDENCIES ${PROJECT_NAME}_nodelet scenario_monitor
    TIMEOUT 600)
  # The map's health through the stack: a knocked and a missing reflector named.
  catkin_add_nosetests(test/test_map_health.py DEPENDENCIES ${PROJECT_NAME}_nodelet scenario_monitor
    TIMEOUT 600)
  # The reflector survey from a recorded drive (survey_reflectors), and survey_eval.
  catkin_add_nosetests(test/test_survey.py DEPENDENCIES ${PROJECT_NAME}_nodelet scenario_monitor survey_eval
    TIMEOUT 600)
  # A robot and a remote workstation in two network namespaces: rviz under Xvfb, the goal
  # and rosbag record on the workstation, the bag replayed (needs root); the screenshot kept
  # as an artifact.
  catkin_add_nosetests(test/test_two_hosts.py DEPENDENCIES ${PROJECT_NAME}_nodelet TIMEOUT 300)
  # Alone: the lock-stepped runs and the recorder want both cores.
  set_tests_properties(_ctest_${PROJECT_NAME}_nosetests_test.test_scenarios.py PROPERTIES RUN_SERIAL TRUE)
  # One recorded run at a time: each records a stack at 4 x real time with a recorder on two
  # cores, and their tolerances (the replay's 5 mm, the survey's zero outliers) were measured
  # with the recording alone. In CI at a6aeef0 two ran side by side and the survey had one
  # outlier in about 5800 observations (cause not found; the test now names it).
  set_tests_properties(_ctest_${PROJECT_NAME}_nosetests_test.test_replay_run.py
                       _ctest_${PROJECT_NAME}_nosetests_test.test_map_health.py
                       _ctest_${PROJECT_NAME}_nosetests_test.test_survey.py
                       PROPERTIES RESOURCE_LOCK sim_recording)
endif()
