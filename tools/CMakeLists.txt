# What the tools share on their command lines (CLI11, header-only): option groups and the
# mapping from errors to exit codes (tools/common/tool_cli.h). Static: nothing installs it.
file(GLOB TOOL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(sign_hand_tool_cli STATIC ${TOOL_COMMON_SOURCES})
target_include_directories(sign_hand_tool_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(sign_hand_tool_cli PUBLIC sign_hand_core CLI11::CLI11)
sign_hand_warnings(sign_hand_tool_cli)

# Offline tools: one executable per tools/<name>.cpp, named <name> (rosrun sign_hand <name>),
# over the libraries it needs and never roscpp. The ROS helpers are in ros/.
# Target sign_hand_<name> (sign_hand_add_executable).
function(sign_hand_add_tool name)
  sign_hand_add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(sign_hand_${name} ${ARGN})
endfunction()

sign_hand_add_tool(bench_dtw sign_hand_sim sign_hand_tool_cli)
# Makes its own simulated signers, enrols them (eval/enrolment.h).
sign_hand_add_tool(bench_enrol sign_hand_eval sign_hand_sim sign_hand_tool_cli)
sign_hand_add_tool(bench_spotter sign_hand_sim sign_hand_tool_cli)
sign_hand_add_tool(bench_static sign_hand_core sign_hand_tool_cli)
sign_hand_add_tool(evaluate sign_hand_eval sign_hand_tool_cli)
sign_hand_add_tool(export_grt sign_hand_core sign_hand_tool_cli)
# score_sessions runs classifier_node's parameter table (sign_hand_ros; no roscpp).
sign_hand_add_tool(score_sessions sign_hand_eval sign_hand_sim sign_hand_ros sign_hand_tool_cli)
# Reads and writes a servo board's calibration over its serial port.
sign_hand_add_tool(servo_config sign_hand_actuate CLI11::CLI11)
# Writes bags: rosbag_storage and the message conversions, no roscpp.
sign_hand_add_tool(simulate sign_hand_sim sign_hand_ros sign_hand_tool_cli
  ${rosbag_storage_LIBRARIES})
sign_hand_add_tool(train sign_hand_eval sign_hand_tool_cli)
# The spotting calibration simulates the training subjects' sessions and runs the spotter with
# classifier_node's parameter table's defaults (sign_hand_ros; no roscpp).
sign_hand_add_tool(train_gestures sign_hand_eval sign_hand_sim sign_hand_ros sign_hand_tool_cli)

# Every tools/*.cpp must be listed above: a new tool states what it links.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(NOT TARGET sign_hand_${name})
    message(FATAL_ERROR "tools/${name}.cpp: add sign_hand_add_tool(${name} <libraries>) to tools/CMakeLists.txt")
  endif()
endforeach()

add_subdirectory(ros)
