# sign_hand_actuate: from a recognised label to bytes on the serial line (protocol, ports, link,
# channel, pose and trajectory tables, the URDF joint limits) and the servo board's emulator.
sign_hand_add_library(sign_hand_actuate)
target_include_directories(sign_hand_actuate SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sign_hand_actuate PUBLIC sign_hand_core ${urdfdom_LIBRARIES} Threads::Threads util)
# yaml-cpp: the pose and trajectory files (src/yaml_table.h; no public header includes it).
target_include_directories(sign_hand_actuate SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(sign_hand_actuate PRIVATE ${YAML_CPP_LIBRARIES})
