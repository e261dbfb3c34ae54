# classifier_node: every .cpp in src/ (main.cpp plus the node's own glue) makes one executable.
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NODE_SOURCES)
  add_executable(classifier_node ${NODE_SOURCES})
  target_include_directories(classifier_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(classifier_node sign_hand_ros)
  install(TARGETS classifier_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
