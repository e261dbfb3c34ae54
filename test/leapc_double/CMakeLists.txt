# The LeapC test double (README.md here) and leap_motion_node built against it: the same
# sources as the node, compiled with SIGN_HAND_HAVE_LEAPC against the double's LeapC.h and
# linked to its libLeapC.so. Used by test/rostest/leapc_double.test; never installed.
add_library(sign_hand_leapc_double SHARED leapc_double.cpp)
target_include_directories(sign_hand_leapc_double PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Its own folder, so that no real node can load it through devel/lib on LD_LIBRARY_PATH.
set_target_properties(sign_hand_leapc_double PROPERTIES
  OUTPUT_NAME LeapC VERSION 5.0.0 SOVERSION 5
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/sign_hand_leapc_double)

file(GLOB node_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/leap_motion_node/src/*.cpp)
add_executable(sign_hand_leap_motion_node_leapc_double ${node_sources})
set_target_properties(sign_hand_leap_motion_node_leapc_double PROPERTIES OUTPUT_NAME leap_motion_node_leapc_double)
target_compile_definitions(sign_hand_leap_motion_node_leapc_double PRIVATE SIGN_HAND_HAVE_LEAPC=1)
target_include_directories(sign_hand_leap_motion_node_leapc_double BEFORE PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/leap_motion_node/src)
# Whatever the real node links, except a real SDK found on this machine.
get_target_property(node_libs ${SIGN_HAND_LEAP_MOTION_TARGET} LINK_LIBRARIES)
list(REMOVE_ITEM node_libs LeapC::LeapC)
target_link_libraries(sign_hand_leap_motion_node_leapc_double ${node_libs} sign_hand_leapc_double)
