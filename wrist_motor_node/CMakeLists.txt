# wrist_motor_node: every .cpp in src/ (main.cpp plus the node's own glue) makes one executable.
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NODE_SOURCES)
  add_executable(wrist_motor_node ${NODE_SOURCES})
  target_include_directories(wrist_motor_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(wrist_motor_node sign_hand_ros)
  install(TARGETS wrist_motor_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
