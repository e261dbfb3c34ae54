# sign_hand_core: the ROS-free library. Every .cpp under src/ belongs to it, so adding a stage
# means adding files, not editing this list.
file(GLOB_RECURSE SIGN_HAND_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sign_hand_core ${SIGN_HAND_CORE_SOURCES})
target_include_directories(sign_hand_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(sign_hand_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sign_hand_core PUBLIC LibSVM::LibSVM ${urdfdom_LIBRARIES} Threads::Threads util
  PkgConfig::CAIRO ZLIB::ZLIB ${YAML_CPP_LIBRARIES})
target_include_directories(sign_hand_core SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIR})
set_target_properties(sign_hand_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS sign_hand_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
