# The ROS helpers: executables that talk to a ROS master (roscpp), named after their file.
# Target sign_hand_<name> (sign_hand_add_executable).
function(sign_hand_add_ros_tool name)
  sign_hand_add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(sign_hand_${name} ${ARGN} ${catkin_LIBRARIES})
  add_dependencies(sign_hand_${name} ${PROJECT_NAME}_generate_messages_cpp)
endfunction()

sign_hand_add_ros_tool(demo_monitor sign_hand_ros sign_hand_eval)
sign_hand_add_ros_tool(robot_joint_states sign_hand_actuate)
sign_hand_add_ros_tool(servo_emulator sign_hand_actuate)
sign_hand_add_ros_tool(bench_flood sign_hand_ros sign_hand_sim)
sign_hand_add_ros_tool(leap_frame_publisher)
sign_hand_add_ros_tool(hand_markers)
