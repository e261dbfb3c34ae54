#include "sign_hand/ros/logger_services.h"

#include <ros/names.h>
#include <ros/ros.h>
#include <ros/service_manager.h>

// Only the version macros: rosconsole links log4cxx, this file does not use it.
#if __has_include(<log4cxx/log4cxx.h>)
#include <log4cxx/log4cxx.h>
#endif

namespace sign_hand {

bool guardLoggerServices() {
#if defined(LOG4CXX_VERSION_MAJOR) && LOG4CXX_VERSION_MAJOR >= 1
  const std::string service = ros::names::resolve("~get_loggers");
  if (!ros::ServiceManager::instance()->unadvertiseService(service)) return false;
  ROS_DEBUG("%s withdrawn: rosconsole on log4cxx %d.%d crashes on its second call", service.c_str(),
            LOG4CXX_VERSION_MAJOR, LOG4CXX_VERSION_MINOR);
  return true;
#else
  return false;
#endif
}

}  // namespace sign_hand
