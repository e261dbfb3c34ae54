sign_hand_add_node(recorder_node sign_hand_ros_params)
# The issue and README call it `rosrun sign_hand recorder`: the same executable under the
# shorter name, as a symlink beside it (devel space) and in the install space.
add_custom_command(TARGET sign_hand_recorder_node POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink recorder_node $<TARGET_FILE_DIR:sign_hand_recorder_node>/recorder
  VERBATIM)
install(CODE "execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink recorder_node
  \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/recorder)")
