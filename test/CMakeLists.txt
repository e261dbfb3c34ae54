# Unit tests, one folder per library: one gtest executable per test/<library>/test_*.cpp,
# linked with that library (and nothing above it, so a test cannot lean on a higher layer).
# test/support/ holds the helpers the tests share (test_util.h).
set(SIGN_HAND_TEST_LIBS_core sign_hand_core)
set(SIGN_HAND_TEST_LIBS_actuate sign_hand_actuate)
set(SIGN_HAND_TEST_LIBS_sim sign_hand_sim)
set(SIGN_HAND_TEST_LIBS_eval sign_hand_eval sign_hand_sim)
# test/ros: the parameter tables (sign_hand_ros, roscpp-free) against config/*.yaml, read
# with yaml-cpp; the motor tables are actuate's.
find_package(yaml-cpp REQUIRED)
set(SIGN_HAND_TEST_LIBS_ros sign_hand_ros sign_hand_actuate ${YAML_CPP_LIBRARIES})
# The dynamic classifiers' tests train on the simulator's synthetic gestures (a test fixture).
set(SIGN_HAND_TEST_EXTRA_test_dhmm sign_hand_sim)
set(SIGN_HAND_TEST_EXTRA_test_dtw_classifier sign_hand_sim)
set(SIGN_HAND_TEST_EXTRA_test_dtw_preprocessing sign_hand_sim)
set(SIGN_HAND_TEST_EXTRA_test_dtw_large_search sign_hand_sim)
# The figure tests decode the PNGs they wrote with cairo.
set(SIGN_HAND_TEST_EXTRA_test_figure PkgConfig::CAIRO)
set(SIGN_HAND_TEST_EXTRA_test_eval_plots PkgConfig::CAIRO)
foreach(library core actuate sim eval ros)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${library}/test_*.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    if(TARGET ${name})
      target_compile_definitions(${name} PRIVATE SIGN_HAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
      # Unit tests use gtest_main; they need no ROS.
      target_link_libraries(${name} ${SIGN_HAND_TEST_LIBS_${library}} ${SIGN_HAND_TEST_EXTRA_${name}}
        gtest_main)
      # Warnings as for the libraries (-Werror too when asked): an EXPECT in an unbraced if
      # trips -Wdangling-else, so such ifs take braces.
      sign_hand_warnings(${name})
    endif()
  endforeach()
endforeach()

# No library includes a header of a library above it (scripts/check_includes.sh).
# (One quoted command: run_tests.py would take the script's --xml as its own option.)
catkin_run_tests_target(include_layers check check_includes.xml
  COMMAND "${PROJECT_SOURCE_DIR}/scripts/check_includes.sh --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/check_includes.xml"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every C/C++ source is as clang-format makes it (.clang-format; scripts/check_format.sh).
catkin_run_tests_target(style check check_format.xml
  COMMAND "${PROJECT_SOURCE_DIR}/scripts/check_format.sh --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/check_format.xml")

# The LeapC test double and leap_motion_node built against it (test/leapc_double/README.md).
add_subdirectory(leapc_double)

# Node tests: test/rostest/<name>.test; when <name>.cpp sits beside it, it is the gtest node.
find_package(rostest REQUIRED)
file(GLOB ROS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rostest/*.test)
foreach(launch ${ROS_TESTS})
  get_filename_component(name ${launch} NAME_WE)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rostest/${name}.cpp)
    add_rostest_gtest(${name}_node ${launch} ${CMAKE_CURRENT_SOURCE_DIR}/rostest/${name}.cpp)
    target_link_libraries(${name}_node sign_hand_ros sign_hand_actuate sign_hand_sim sign_hand_eval
      ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
    sign_hand_warnings(${name}_node)
  else()
    add_rostest(${launch})
  endif()
endforeach()

# Launch files: roslaunch-check on each (syntax, includes, node types, declared dependencies),
# with the arguments a file cannot go without (view_robot's rviz is not a dependency of the tests).
find_package(roslaunch REQUIRED)
set(SIGN_HAND_LAUNCH_CHECK_ARGS_record subject:=p01)
set(SIGN_HAND_LAUNCH_CHECK_ARGS_enrol name:=p01)
set(SIGN_HAND_LAUNCH_CHECK_ARGS_view_robot rviz:=false)
file(GLOB LAUNCH_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/launch/*.launch)
foreach(launch ${LAUNCH_FILES})
  get_filename_component(name ${launch} NAME_WE)
  roslaunch_add_file_check(${launch} ${SIGN_HAND_LAUNCH_CHECK_ARGS_${name}})
endforeach()

# Every README `name:=value` is an argument of its launch file; every argument has a doc=.
catkin_run_tests_target("pyunit" "launch_args" "pyunit-launch_args.xml"
  COMMAND "${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/launch_args_test.py --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-launch_args.xml")

# The replay source's bag reader, built from leap_motion_node's own source (it is not a
# library): damaged bags are refused naming the bag (test/nodes/test_recorded_source.cpp).
catkin_add_gtest(test_recorded_source ${CMAKE_CURRENT_SOURCE_DIR}/nodes/test_recorded_source.cpp
  ${PROJECT_SOURCE_DIR}/leap_motion_node/src/recorded_source.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(TARGET test_recorded_source)
  target_compile_definitions(test_recorded_source PRIVATE SIGN_HAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_recorded_source PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
    ${PROJECT_SOURCE_DIR}/leap_motion_node/src)
  target_link_libraries(test_recorded_source sign_hand_ros ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_recorded_source ${PROJECT_NAME}_generate_messages_cpp)
  sign_hand_warnings(test_recorded_source)
endif()
