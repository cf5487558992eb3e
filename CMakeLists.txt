# Top-level CMakeLists.txt of the nav stack workspace.
#
# This is catkin's toplevel.cmake (catkin 0.8, /usr/share/catkin/cmake/toplevel.cmake),
# committed as a file instead of the usual symlink so that the repository builds on its
# own (scripts/build.sh) and as src/ of a workspace (catkin_make). Two additions, both at
# the end: RelWithDebInfo as the default build type, and catkin_lint as a test.

cmake_minimum_required(VERSION 3.10)

project(Project)

set(CATKIN_TOPLEVEL TRUE)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# search for catkin within the workspace
set(_cmd "catkin_find_pkg" "catkin" "${CMAKE_SOURCE_DIR}")
execute_process(COMMAND ${_cmd}
  RESULT_VARIABLE _res
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _err
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_STRIP_TRAILING_WHITESPACE
)
if(NOT _res EQUAL 0 AND NOT _res EQUAL 2)
  # searching fot catkin resulted in an error
  string(REPLACE ";" " " _cmd_str "${_cmd}")
  message(FATAL_ERROR "Search for 'catkin' in workspace failed (${_cmd_str}): ${_err}")
endif()

# include catkin from workspace or via find_package()
if(_res EQUAL 0)
  set(catkin_EXTRAS_DIR "${CMAKE_SOURCE_DIR}/${_out}/cmake")
  # include all.cmake without add_subdirectory to let it operate in same scope
  include(${catkin_EXTRAS_DIR}/all.cmake NO_POLICY_SCOPE)
  add_subdirectory("${_out}")

else()
  # use either CMAKE_PREFIX_PATH explicitly passed to CMake as a command line argument
  # or CMAKE_PREFIX_PATH from the environment
  if(NOT DEFINED CMAKE_PREFIX_PATH)
    if(NOT "$ENV{CMAKE_PREFIX_PATH}" STREQUAL "")
      if(NOT WIN32)
        string(REPLACE ":" ";" CMAKE_PREFIX_PATH $ENV{CMAKE_PREFIX_PATH})
      else()
        set(CMAKE_PREFIX_PATH $ENV{CMAKE_PREFIX_PATH})
      endif()
    endif()
  endif()

  # list of catkin workspaces
  set(catkin_search_path "")
  foreach(path ${CMAKE_PREFIX_PATH})
    if(EXISTS "${path}/.catkin")
      list(FIND catkin_search_path ${path} _index)
      if(_index EQUAL -1)
        list(APPEND catkin_search_path ${path})
      endif()
    endif()
  endforeach()

  # search for catkin in all workspaces
  set(CATKIN_TOPLEVEL_FIND_PACKAGE TRUE)
  find_package(catkin QUIET
    NO_POLICY_SCOPE
    PATHS ${catkin_search_path})
  unset(CATKIN_TOPLEVEL_FIND_PACKAGE)

  if(NOT catkin_FOUND)
    message(FATAL_ERROR "find_package(catkin) failed. catkin was neither found in the workspace nor in the CMAKE_PREFIX_PATH. One reason may be that no ROS setup.sh was sourced before.")
  endif()
endif()

# Compiler gates for the stack's own code (README, "Quality gates"). They are set here,
# before the packages are added, so they reach every target of the workspace and nothing
# else: ROS, Eigen and OpenCV headers come from system include folders, where GCC and
# clang do not warn, and generated message headers are included as SYSTEM by each package.
option(NAV_WERROR "Treat compiler warnings in the stack's own code as errors" OFF)
set(NAV_SANITIZE "" CACHE STRING
    "Build with sanitizers: empty, 'address,undefined' or 'thread'")
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion)
if(NAV_WERROR)
  add_compile_options(-Werror)
endif()
# RelWithDebInfo with line tables only (-g1, after the build type's -g, so it wins): crash
# backtraces and sanitizer reports keep file:line, for about a quarter less compile time
# than -g (measured on nav_kalman's localizer_ros.cpp: 9.7 -> 7.5 s). NAV_FULL_DEBUG_INFO=ON
# keeps -g (locals and types in gdb); a Debug build always has it.
option(NAV_FULL_DEBUG_INFO "RelWithDebInfo with full debug information (-g) instead of -g1" OFF)
if(NOT NAV_FULL_DEBUG_INFO)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()
if(NAV_SANITIZE)
  # -g1 (after the build type's -g, so it wins): line tables, all that a sanitizer's
  # stack trace needs, for about a quarter less compile time than -g (measured on three
  # of our heaviest files: 14.8 -> 11.6 s, 11.7 -> 7.9 s, 9.8 -> 7.0 s).
  add_compile_options(-fsanitize=${NAV_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=${NAV_SANITIZE})
  if(NAV_SANITIZE MATCHES "address")
    # Under ASan, Eigen (Memory.h) does not trust malloc's alignment and allocates with its
    # own aligned wrapper, while the system's libraries built with Eigen (orocos-kdl, which
    # tf2_geometry_msgs links into nav_kalman_ros) use malloc: a matrix resized by KDL's copy
    # of an Eigen template and freed by ours was an "overflow" (found in a build at -O1, where
    # those templates were not inlined; at -O2 the inlining hides it). ASan's malloc is
    # 16-byte aligned on x86-64, all that Eigen asks for here (no AVX), so ours allocates as
    # theirs does. (-O1 itself compiles 28 % faster, but in CI at a2839e8 a real-time closed
    # loop of robot.launch on the emulators fell behind in that build: Fig. 9 landmark mode,
    # localization max 15.3 mm against 1 cm. The sanitizer builds stay at -O2.)
    add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endif()

catkin_workspace()

# catkin_lint -W2 over every package of the workspace, as a ctest test. It runs with
# /usr/bin first on PATH (see ../shared/ROS_ON_DEBIAN.md: the pyenv python3 does not
# see catkin_pkg).
find_program(CATKIN_LINT_EXECUTABLE catkin_lint PATHS /usr/bin NO_DEFAULT_PATH)
# With testing on, a missing test tool fails here rather than silently dropping its tests
# (catkin only warns when it finds no GTest; rostest is REQUIRED in every package).
if(CATKIN_ENABLE_TESTING AND NOT GTEST_FOUND)
  message(FATAL_ERROR "GTest not found (catkin's gtest.cmake): install googletest "
                      "(scripts/install_deps.sh), or configure with -DCATKIN_ENABLE_TESTING=OFF")
endif()
if(CATKIN_ENABLE_TESTING AND NOT CATKIN_LINT_EXECUTABLE)
  message(FATAL_ERROR "catkin_lint not found in /usr/bin: install catkin-lint "
                      "(scripts/install_deps.sh), or configure with -DCATKIN_ENABLE_TESTING=OFF")
endif()
if(CATKIN_ENABLE_TESTING)
  add_test(NAME catkin_lint
    COMMAND ${CMAKE_COMMAND} -E env PATH=/usr/bin:/bin
            ${CATKIN_LINT_EXECUTABLE} -W2 --strict ${CMAKE_SOURCE_DIR})
endif()
