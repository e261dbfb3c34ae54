# One executable per tools/<name>.cpp, named <name> (rosrun sign_hand <name>; target sign_hand_<name>).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  sign_hand_add_executable(${name} ${src})
endforeach()
