cmake_minimum_required(VERSION 3.16)
project(sign_hand)

# One library a folder, each with its own include root (see README.md "Layout"); a library
# includes and links only the ones below it (scripts/check_includes.sh checks the includes):
#   core/      sign_hand_core     ROS-free: frame, util, pre-processing, features, classifiers,
#                                 dynamic, pipeline (+ post-processing), data files, record, source
#   actuate/   sign_hand_actuate  serial protocol, ports, motor link and channel, pose and
#                                 trajectory tables, URDF joint limits, servo emulator  -> core
#   sim/       sign_hand_sim      the hand and Leap simulator                  -> core, actuate
#   eval/      sign_hand_eval     protocols, search, calibration, reports, figures  -> core
#   ros/       sign_hand_ros      message <-> core conversions, node parameter tables
#                                 (roscpp-free)                        -> core
#              sign_hand_ros_params  reads a parameter table from ~     -> ros, roscpp
#              sign_hand_ros_motors  the motor nodes' ROS wiring   -> ros_params, actuate
#   *_node/    one roscpp node each, a short main over the libraries
#   enrol/     enrol: a node (records a new signer) and, with --recording, an offline tool
#   tools/     offline tools (no roscpp); tools/ros/ the ROS helpers
#   firmware/  the servo boards' AVR firmware, and its simavr harness (node, tests, bench)
# Release unless the user chose a build type (-DCMAKE_BUILD_TYPE=Debug, catkin build's profile):
# a package-scope default, so other packages of a shared workspace are not affected.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# The project's own targets warn; -Werror makes warnings fail the build (scripts/test.sh and CI
# turn it on; a lab PC with another compiler may build without it).
option(SIGN_HAND_WERROR "Treat compiler warnings in sign_hand's own targets as errors" OFF)
function(sign_hand_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SIGN_HAND_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(catkin REQUIRED COMPONENTS roscpp roslib rosbag rosbag_storage roscpp_serialization rostime
  std_msgs sensor_msgs message_generation
  # Fitting into a larger graph (README "In your own robot's graph"): /diagnostics, ~enable and
  # ~reload services, the device frame in TF, the tracked hand as rviz markers, live tuning.
  diagnostic_updater std_srvs geometry_msgs tf2_ros visualization_msgs dynamic_reconfigure)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(LibSVM REQUIRED)
# Infrastructure from Debian's libraries: figures (cairo), the frame files' CRC-32 (zlib), the
# pose and trajectory tables (yaml-cpp), the tools' command lines (CLI11, header-only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
# CLI11: Debian 12's package; where there is none (Ubuntu 20.04, Debian 11: rosdep key cli11 is
# null on focal) the unchanged 2.1.2 headers in third_party/CLI11 stand in.
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  message(STATUS "sign_hand: CLI11 not installed: using third_party/CLI11 (2.1.2, headers only)")
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/third_party/CLI11/include)
endif()
# The Leap SDK is optional: the LeapC frame source is compiled only where the SDK is installed
# (the lab PC). Elsewhere the replay and simulator sources stand in. See README "Leap SDK on the
# lab PC". On the lab PC, -DSIGN_HAND_WITH_LEAPC=ON makes a missing SDK a configure error.
option(SIGN_HAND_WITH_LEAPC "Require the Ultraleap SDK (LeapC): fail to configure without it" OFF)
if(SIGN_HAND_WITH_LEAPC)
  find_package(LeapC REQUIRED)
else()
  find_package(LeapC QUIET)
endif()
if(LeapC_FOUND)
  message(STATUS "sign_hand: LeapC found (${LEAPC_LIBRARY}): leap_motion_node gets source:=leapc")
else()
  message(STATUS "sign_hand: LeapC not found: leap_motion_node has no source:=leapc "
                 "(-DLEAPC_ROOT=<SDK dir>; -DSIGN_HAND_WITH_LEAPC=ON makes this an error)")
endif()

add_message_files(FILES
  FingerData.msg
  HandFrame.msg
  Prediction.msg
  MotorCommand.msg
  GroundTruth.msg
  ServoPulses.msg
)
generate_messages(DEPENDENCIES std_msgs)
# Live tuning (dynamic_reconfigure): the classifier's rejection, gate, hold and debounce, the
# motor nodes' trajectory rate. Headers <sign_hand/ClassifierConfig.h>, <sign_hand/MotorConfig.h>.
generate_dynamic_reconfigure_options(cfg/Classifier.cfg cfg/Motor.cfg)

set(SIGN_HAND_LIBRARIES sign_hand_core sign_hand_actuate sign_hand_sim sign_hand_eval sign_hand_ros
  sign_hand_ros_params sign_hand_ros_motors)
catkin_package(
  INCLUDE_DIRS core/include actuate/include sim/include eval/include ros/include
  LIBRARIES ${SIGN_HAND_LIBRARIES}
  CATKIN_DEPENDS roscpp roslib rosbag std_msgs sensor_msgs message_runtime diagnostic_updater
    std_srvs geometry_msgs tf2_ros visualization_msgs dynamic_reconfigure
  DEPENDS EIGEN3 LIBSVM urdfdom
)

# A library: every .cpp under <dir>/src, headers under <dir>/include/sign_hand/<dir>/.
function(sign_hand_add_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(${name} ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  sign_hand_warnings(${name})
  install(TARGETS ${name}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/sign_hand/
    DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/sign_hand)
endfunction()

# An executable of the package: target sign_hand_<name> (target names are global in a catkin_make
# workspace, so they carry the package's name), file <name> (rosrun sign_hand <name>), installed.
# The caller links what it needs.
function(sign_hand_add_executable name)
  add_executable(sign_hand_${name} ${ARGN})
  set_target_properties(sign_hand_${name} PROPERTIES OUTPUT_NAME ${name})
  sign_hand_warnings(sign_hand_${name})
  install(TARGETS sign_hand_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

# A node: every .cpp in <dir>/src (main.cpp plus the node's own glue) makes one executable
# named after the folder, over roscpp and the libraries given.
function(sign_hand_add_node name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  sign_hand_add_executable(${name} ${sources})
  target_include_directories(sign_hand_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(sign_hand_${name} ${ARGN} ${catkin_LIBRARIES})
endfunction()

add_subdirectory(core)
add_subdirectory(actuate)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(ros)
add_subdirectory(leap_motion_node)
add_subdirectory(classifier_node)
add_subdirectory(hand_motor_node)
add_subdirectory(wrist_motor_node)
add_subdirectory(recorder_node)
add_subdirectory(enrol)
add_subdirectory(tools)
# The servo boards' firmware (avr-gcc) and its simavr firmware-in-the-loop harness and tests.
add_subdirectory(firmware)

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
endif()

# The install space: each library installs its headers (sign_hand_add_library, ros/); here is
# what the launch files load. The generated datasets are build products of
# scripts/generate_datasets.sh, not part of the package.
# Each folder is installed by its contents: the test workspace reaches the sources through
# symlinks (scripts/common.sh), and installing the link would leave an install space that
# points back into the checkout (and takes datasets/generated with it). Only datasets/ has a
# generated/ to leave out.
foreach(dir launch config urdf datasets)
  # The folder's real path: CMake installs a linked folder as the link, even as "dir/".
  get_filename_component(real_dir ${CMAKE_CURRENT_SOURCE_DIR}/${dir} REALPATH)
  install(DIRECTORY ${real_dir}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir}
    PATTERN generated EXCLUDE)
endforeach()
