# Finds the Ultraleap LeapC SDK (Gemini, SDK 5.4 or newer). Defines LeapC_FOUND, LEAPC_LIBRARY,
# LEAPC_INCLUDE_DIR and the target LeapC::LeapC.
#
# Looks, in this order, at:
#   1. LEAPC_ROOT (-DLEAPC_ROOT=<dir> or the environment variable): an SDK unpacked anywhere,
#      <root>/include/LeapC.h and <root>/lib/libLeapC.so (or <root>/LeapSDK/...);
#   2. the CMake package config of the tracking service's Debian package (find_package(LeapSDK 5),
#      target LeapSDK::LeapC). The package installs it under
#      /usr/share/doc/ultraleap-hand-tracking-service/lib/cmake/LeapSDK, which CMake does not
#      search by default; it is given here, as is Linux ARM's /opt/ultraleap/LeapSDK;
#   3. the files themselves: LeapC.h in /usr/include (the service package) or
#      /opt/ultraleap/LeapSDK/include (Linux ARM); libLeapC.so in
#      /usr/lib/ultraleap-hand-tracking-service (the service package) or /opt/ultraleap/LeapSDK/lib,
#      also a lone libLeapC.so.5 where the unversioned development link is missing.
# <root>/lib/x64 is the Windows SDK layout and is searched on Windows only.
if(NOT LEAPC_ROOT AND DEFINED ENV{LEAPC_ROOT})
  set(LEAPC_ROOT $ENV{LEAPC_ROOT})
endif()
set(_leapc_roots)
if(LEAPC_ROOT)
  set(_leapc_roots ${LEAPC_ROOT} ${LEAPC_ROOT}/LeapSDK)
endif()
set(_leapc_system_roots /usr/share/doc/ultraleap-hand-tracking-service /opt/ultraleap/LeapSDK /opt/LeapSDK)

# 2. The package config (prefix search: <prefix>/lib/cmake/LeapSDK/LeapSDKConfig.cmake).
find_package(LeapSDK 5 QUIET CONFIG HINTS ${_leapc_roots} PATHS ${_leapc_system_roots})
if(LeapSDK_FOUND AND TARGET LeapSDK::LeapC)
  if(NOT TARGET LeapC::LeapC)
    add_library(LeapC::LeapC INTERFACE IMPORTED)
    set_target_properties(LeapC::LeapC PROPERTIES INTERFACE_LINK_LIBRARIES LeapSDK::LeapC)
  endif()
  set(LEAPC_LIBRARY LeapSDK::LeapC)
  set(LEAPC_INCLUDE_DIR "(from ${LeapSDK_DIR})")
  set(LeapC_FOUND TRUE)
  if(NOT LeapC_FIND_QUIETLY)
    message(STATUS "Found LeapC: LeapSDK ${LeapSDK_VERSION} package config in ${LeapSDK_DIR}")
  endif()
  return()
endif()

# 1 and 3. The header and the library themselves.
set(_leapc_lib_suffixes lib)
if(WIN32)
  list(APPEND _leapc_lib_suffixes lib/x64)
endif()
find_path(LEAPC_INCLUDE_DIR LeapC.h
  HINTS ${_leapc_roots}
  PATH_SUFFIXES include
  PATHS /usr /usr/local /opt/ultraleap/LeapSDK /opt/LeapSDK)
find_library(LEAPC_LIBRARY NAMES LeapC libLeapC.so.5
  HINTS ${_leapc_roots}
  PATH_SUFFIXES ${_leapc_lib_suffixes}
  PATHS /usr/lib/ultraleap-hand-tracking-service /usr/lib /usr/local/lib /opt/ultraleap/LeapSDK/lib /opt/LeapSDK/lib)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LeapC
  REQUIRED_VARS LEAPC_LIBRARY LEAPC_INCLUDE_DIR
  REASON_FAILURE_MESSAGE
    "install Ultraleap's hand-tracking service package (LeapC.h in /usr/include, libLeapC.so in /usr/lib/ultraleap-hand-tracking-service/) or pass -DLEAPC_ROOT=<SDK directory> (README \"Leap SDK on the lab PC\")")
if(LeapC_FOUND AND NOT TARGET LeapC::LeapC)
  add_library(LeapC::LeapC UNKNOWN IMPORTED)
  set_target_properties(LeapC::LeapC PROPERTIES
    IMPORTED_LOCATION "${LEAPC_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LEAPC_INCLUDE_DIR}")
endif()
unset(_leapc_roots)
unset(_leapc_system_roots)
unset(_leapc_lib_suffixes)
