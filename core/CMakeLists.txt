# sign_hand_core: the ROS-free recognition pipeline. Every .cpp under src/ belongs to it, so
# adding a stage means adding files, not editing this list.
sign_hand_add_library(sign_hand_core)
target_include_directories(sign_hand_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
# zlib: the CRC-32 of the frame files' blocks and of the model files' bodies
# (data/frame_file.cpp, classify/model_file.cpp; no public header includes zlib.h).
target_link_libraries(sign_hand_core PUBLIC LibSVM::LibSVM Threads::Threads PRIVATE ZLIB::ZLIB)
