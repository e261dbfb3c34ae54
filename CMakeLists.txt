cmake_minimum_required(VERSION 3.16)
project(sign_hand)

# The pipeline, one folder a stage (see README.md "Layout"):
#   core/        ROS-free library: frame model, pre-processing, features, classifiers, models,
#                post-processing, actuation protocol, data files, hand simulator
#   ros/         the thin ROS glue every node shares (message <-> core conversions)
#   *_node/      one roscpp node each, a short main over core/
#   tools/       one executable per file: train, simulate, servo emulator, benchmarks, ...
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(catkin REQUIRED COMPONENTS roscpp roslib rosbag std_msgs sensor_msgs message_generation)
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
find_package(CLI11 REQUIRED)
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
)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS core/include ros/include
  LIBRARIES sign_hand_core sign_hand_ros
  CATKIN_DEPENDS roscpp roslib rosbag std_msgs sensor_msgs message_runtime
  DEPENDS EIGEN3
)

# A node: every .cpp in <dir>/src (main.cpp plus the node's own glue) makes one executable
# named after the folder, over the shared ROS glue.
function(sign_hand_add_node name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} sign_hand_ros)
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

add_subdirectory(core)
add_subdirectory(ros)
add_subdirectory(leap_motion_node)
add_subdirectory(classifier_node)
add_subdirectory(hand_motor_node)
add_subdirectory(wrist_motor_node)
add_subdirectory(recorder_node)
add_subdirectory(tools)

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
endif()

install(DIRECTORY launch config urdf datasets
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
