# The servo boards' firmware (plain avr-gcc through firmware/Makefile) and, where simavr is
# installed, the firmware-in-the-loop harness: a node running the real images on emulated
# ATmega328Ps behind ptys, its gtests and rostest, and the timing bench.
find_program(SIGN_HAND_AVR_GXX avr-g++)
find_program(SIGN_HAND_MAKE NAMES make gmake)
set(SIGN_HAND_FIRMWARE_DIR ${CMAKE_BINARY_DIR}/firmware)
if(NOT SIGN_HAND_AVR_GXX)
  message(STATUS "sign_hand: avr-g++ not found (Debian gcc-avr, avr-libc): firmware not built")
  return()
endif()
# Always run make (it knows the dependencies); it prints the memory report when it links.
add_custom_target(sign_hand_firmware ALL
  COMMAND ${CMAKE_COMMAND} -E env MAKEFLAGS= ${SIGN_HAND_MAKE} --no-print-directory -C ${CMAKE_CURRENT_SOURCE_DIR}
          BUILD=${SIGN_HAND_FIRMWARE_DIR}
  COMMENT "firmware: ${SIGN_HAND_FIRMWARE_DIR}/sign_hand_{hand,wrist}.hex"
  VERBATIM)
install(FILES ${SIGN_HAND_FIRMWARE_DIR}/sign_hand_hand.hex ${SIGN_HAND_FIRMWARE_DIR}/sign_hand_wrist.hex
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/firmware OPTIONAL)

# Found directly rather than through simavr.pc, which requires libelf.pc (libelf-dev) only for
# static linking.
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(SIMAVR_LIBRARY simavr)
if(NOT SIMAVR_INCLUDE_DIR OR NOT SIMAVR_LIBRARY)
  message(STATUS "sign_hand: simavr not found (Debian simavr, libsimavr-dev): no firmware-in-the-loop tests")
  return()
endif()

# The harness: the emulated board (simavr) and its pty bridge, over the actuate library's ports
# and protocol code.
add_library(sign_hand_firmware_sim STATIC sim/avr_board.cpp sim/pty_bridge.cpp)
target_include_directories(sign_hand_firmware_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_include_directories(sign_hand_firmware_sim SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(sign_hand_firmware_sim PUBLIC ${SIMAVR_LIBRARY} sign_hand_actuate)
target_compile_definitions(sign_hand_firmware_sim PUBLIC
  SIGN_HAND_FIRMWARE_DIR="${SIGN_HAND_FIRMWARE_DIR}")
set_target_properties(sign_hand_firmware_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
sign_hand_warnings(sign_hand_firmware_sim)
add_dependencies(sign_hand_firmware_sim sign_hand_firmware)

# The node (rosrun sign_hand firmware_board) and the bench (no roscpp): targets
# sign_hand_<name> (sign_hand_add_executable).
sign_hand_add_executable(firmware_board sim/firmware_board.cpp)
target_link_libraries(sign_hand_firmware_board sign_hand_firmware_sim ${catkin_LIBRARIES})
add_dependencies(sign_hand_firmware_board ${PROJECT_NAME}_generate_messages_cpp)
sign_hand_add_executable(bench_firmware sim/bench_firmware.cpp)
target_link_libraries(sign_hand_bench_firmware sign_hand_firmware_sim)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_firmware_sim sim/test_firmware_sim.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(TARGET test_firmware_sim)
    target_link_libraries(test_firmware_sim sign_hand_firmware_sim gtest_main)
    sign_hand_warnings(test_firmware_sim)
  endif()
  find_package(rostest REQUIRED)
  add_rostest_gtest(firmware_in_the_loop_node sim/firmware_in_the_loop.test sim/firmware_in_the_loop.cpp)
  target_link_libraries(firmware_in_the_loop_node sign_hand_actuate ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(firmware_in_the_loop_node ${PROJECT_NAME}_generate_messages_cpp)
  sign_hand_warnings(firmware_in_the_loop_node)
endif()
