#include "simulator_source.h"

#include <stdexcept>

namespace sign_hand {

// Filled in once the simulator's live API lands (core/sim).
std::unique_ptr<FrameSource> makeSimulatorSource(ros::NodeHandle&) {
  throw std::runtime_error("~source simulator: not available yet in this build");
}

}  // namespace sign_hand
