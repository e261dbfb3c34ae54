# Core unit tests: one gtest executable per test/core/test_*.cpp.
file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(src ${CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(TARGET ${name})
    target_compile_definitions(${name} PRIVATE SIGN_HAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # Core tests use gtest_main; they need no ROS.
    target_link_libraries(${name} sign_hand_core gtest_main)
  endif()
endforeach()

# The LeapC test double and leap_motion_node built against it (test/leapc_double/README.md).
add_subdirectory(leapc_double)

# Node tests: test/rostest/<name>.test; when <name>.cpp sits beside it, it is the gtest node.
find_package(rostest REQUIRED)
file(GLOB ROS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rostest/*.test)
foreach(launch ${ROS_TESTS})
  get_filename_component(name ${launch} NAME_WE)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rostest/${name}.cpp)
    add_rostest_gtest(${name}_node ${launch} ${CMAKE_CURRENT_SOURCE_DIR}/rostest/${name}.cpp)
    target_link_libraries(${name}_node sign_hand_ros ${GTEST_LIBRARIES})
  else()
    add_rostest(${launch})
  endif()
endforeach()
