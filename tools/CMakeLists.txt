# What the tools share on their command lines (CLI11, header-only): option groups and the
# mapping from errors to exit codes (tools/common/tool_cli.h).
file(GLOB TOOL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(sign_hand_tool_cli STATIC ${TOOL_COMMON_SOURCES})
target_include_directories(sign_hand_tool_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(sign_hand_tool_cli PUBLIC sign_hand_core CLI11::CLI11)

# One executable per tools/<name>.cpp, named <name> (rosrun sign_hand <name>).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} sign_hand_ros sign_hand_tool_cli)
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
