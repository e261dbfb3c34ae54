sign_hand_add_node(leap_motion_node)
# The LeapC source is real code only where the SDK was found (cmake/FindLeapC.cmake).
if(LeapC_FOUND)
  target_compile_definitions(leap_motion_node PRIVATE SIGN_HAND_HAVE_LEAPC=1)
  target_link_libraries(leap_motion_node LeapC::LeapC)
endif()
# test/leapc_double builds these sources a second time, against the LeapC test double.
set(SIGN_HAND_LEAP_MOTION_TARGET leap_motion_node PARENT_SCOPE)
