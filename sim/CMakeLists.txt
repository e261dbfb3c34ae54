# sign_hand_sim: the simulated hands and Leap Motion (subjects, postures, gestures, sessions) and
# the synthetic gesture data of the dynamic classifiers' tests and benchmarks.
sign_hand_add_library(sign_hand_sim)
target_include_directories(sign_hand_sim SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sign_hand_sim PUBLIC sign_hand_core sign_hand_actuate ${urdfdom_LIBRARIES})
