# sign_hand_ros: conversions between the messages and the core's types, shared by every node.
file(GLOB SIGN_HAND_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sign_hand_ros ${SIGN_HAND_ROS_SOURCES})
target_include_directories(sign_hand_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(sign_hand_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(sign_hand_ros PUBLIC sign_hand_core ${catkin_LIBRARIES})
add_dependencies(sign_hand_ros ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS sign_hand_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
