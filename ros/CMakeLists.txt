# sign_hand_ros: conversions between the messages and the core's types, and each node's
# parameter table (*_params.cpp). It needs the message headers and ros::Time, not roscpp, so
# offline tools that write bags (simulate) link it without linking roscpp.
add_library(sign_hand_ros src/frame_conversion.cpp src/classifier_params.cpp
  src/leap_motion_params.cpp src/recorder_params.cpp src/enrol_params.cpp)
target_include_directories(sign_hand_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(sign_hand_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(sign_hand_ros PUBLIC sign_hand_core ${roscpp_serialization_LIBRARIES}
  ${rostime_LIBRARIES})
add_dependencies(sign_hand_ros ${PROJECT_NAME}_generate_messages_cpp)
sign_hand_warnings(sign_hand_ros)

# sign_hand_ros_params: reads a node's parameter table from its private namespace
# (ros::NodeHandle, so roscpp), and the logger-service guard (logger_services.h); every node
# links it, no offline tool does.
add_library(sign_hand_ros_params src/param_reader.cpp src/logger_services.cpp)
target_link_libraries(sign_hand_ros_params PUBLIC sign_hand_ros ${catkin_LIBRARIES})
sign_hand_warnings(sign_hand_ros_params)

# sign_hand_ros_motors: the ROS wiring both motor nodes share (runMotorNode).
add_library(sign_hand_ros_motors src/motor_node.cpp)
target_link_libraries(sign_hand_ros_motors PUBLIC sign_hand_ros_params sign_hand_actuate
  ${catkin_LIBRARIES})
add_dependencies(sign_hand_ros_motors ${PROJECT_NAME}_gencfg)
sign_hand_warnings(sign_hand_ros_motors)

install(TARGETS sign_hand_ros sign_hand_ros_params sign_hand_ros_motors
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/sign_hand/
  DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/sign_hand)
