# Finds libsvm (Debian: libsvm-dev). Defines LibSVM::LibSVM, LIBSVM_INCLUDE_DIRS, LIBSVM_LIBRARIES.
find_path(LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm)
find_library(LIBSVM_LIBRARY NAMES svm)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LibSVM DEFAULT_MSG LIBSVM_LIBRARY LIBSVM_INCLUDE_DIR)
if(LibSVM_FOUND AND NOT TARGET LibSVM::LibSVM)
  add_library(LibSVM::LibSVM UNKNOWN IMPORTED)
  set_target_properties(LibSVM::LibSVM PROPERTIES
    IMPORTED_LOCATION "${LIBSVM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIBSVM_INCLUDE_DIR}")
endif()
# The plain variables too: catkin_package(DEPENDS LIBSVM) exports them to packages that use ours.
set(LIBSVM_INCLUDE_DIRS "${LIBSVM_INCLUDE_DIR}")
set(LIBSVM_LIBRARIES "${LIBSVM_LIBRARY}")
