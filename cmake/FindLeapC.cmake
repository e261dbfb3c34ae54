# Finds the Ultraleap LeapC SDK (Gemini / SDK 5.x). Defines LeapC::LeapC and LeapC_FOUND.
#
# Looks, in order, at:
#   -DLEAPC_ROOT=<dir>     an SDK tarball unpacked anywhere (LeapSDK/include/LeapC.h,
#                          LeapSDK/lib/x64/libLeapC.so), or the LEAPC_ROOT environment variable;
#   the CMake package config the tracking service's Debian package installs
#                          (find_package(LeapSDK 5), target LeapSDK::LeapC);
#   the usual system places (/usr/include, /usr/lib/ultraleap-hand-tracking-service, /opt).
if(NOT LEAPC_ROOT AND DEFINED ENV{LEAPC_ROOT})
  set(LEAPC_ROOT $ENV{LEAPC_ROOT})
endif()

find_package(LeapSDK 5 QUIET CONFIG)
if(LeapSDK_FOUND AND TARGET LeapSDK::LeapC)
  if(NOT TARGET LeapC::LeapC)
    add_library(LeapC::LeapC INTERFACE IMPORTED)
    set_target_properties(LeapC::LeapC PROPERTIES INTERFACE_LINK_LIBRARIES LeapSDK::LeapC)
  endif()
  set(LeapC_FOUND TRUE)
  return()
endif()

find_path(LEAPC_INCLUDE_DIR LeapC.h
  HINTS ${LEAPC_ROOT} ${LEAPC_ROOT}/LeapSDK
  PATH_SUFFIXES include
  PATHS /usr /usr/local /opt/ultraleap/LeapSDK /opt/LeapSDK)
find_library(LEAPC_LIBRARY NAMES LeapC
  HINTS ${LEAPC_ROOT} ${LEAPC_ROOT}/LeapSDK
  PATH_SUFFIXES lib/x64 lib
  PATHS /usr/lib/ultraleap-hand-tracking-service /usr /usr/local /opt/ultraleap/LeapSDK /opt/LeapSDK)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LeapC DEFAULT_MSG LEAPC_LIBRARY LEAPC_INCLUDE_DIR)
if(LeapC_FOUND AND NOT TARGET LeapC::LeapC)
  add_library(LeapC::LeapC UNKNOWN IMPORTED)
  set_target_properties(LeapC::LeapC PROPERTIES
    IMPORTED_LOCATION "${LEAPC_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LEAPC_INCLUDE_DIR}")
endif()
