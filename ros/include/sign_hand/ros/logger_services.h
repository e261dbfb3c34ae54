// A known platform hazard (issue 15, README "Known platform hazards"): with Debian 12's
// rosconsole 1.14.3 built against log4cxx 1.0, the second call of any roscpp node's
// ~get_loggers service (rqt_logger_level makes it when it lists a node) crashes the node with
// SIGSEGV. roscpp advertises the service unconditionally in ros::start() (no init option or
// parameter turns it off), so a node withdraws it again right after start-up: a tool then sees
// a node without ~get_loggers (rqt_logger_level leaves it out) instead of killing it.
// ~set_logger_level stays: it does not touch the broken code path, so
// `rosconsole set /node ros.sign_hand debug` still works.
#pragma once

namespace sign_hand {

// Call once after the first ros::NodeHandle exists (ros::start() has run). Withdraws
// ~get_loggers when this build's rosconsole is the affected one (log4cxx >= 1.0); returns true
// if it did. Elsewhere (Noetic's log4cxx 0.10) it does nothing and returns false.
bool guardLoggerServices();

}  // namespace sign_hand
