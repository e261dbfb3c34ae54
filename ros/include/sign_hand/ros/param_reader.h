// Reads a node's parameter table (sign_hand/util/param_table.h) from its private namespace in
// one loop, and reports what the table does not know: a mistyped key in a launch file or YAML
// would otherwise be ignored without a word.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "sign_hand/util/param_table.h"

namespace sign_hand {

struct ParamReadReport {
  // "/leap_motion/rate: expected a number, got a string": the field keeps its default.
  std::vector<std::string> wrong_type;
  // Private keys the table neither lists nor allows ("~static_max_sped").
  std::vector<std::string> unknown;
};

// Sets every field of `table` from `pnh` (an absent key leaves the field at its default),
// then lists the private keys the table does not know (ros::NodeHandle::getParamNames).
// Logs each unknown key as a warning, prefixed `who`; the caller decides what a wrong type
// means (the classifier fails, a motor node warns and keeps the default).
// Values are not checked here: call table.validate() (or restoreInvalid()) next.
ParamReadReport readParams(const ros::NodeHandle& pnh, core::ParamTable& table,
                           const std::string& who);

// readParams() then table.validate(), for the nodes that refuse to start on a bad value: throws
// std::invalid_argument("bad parameters: <every wrong type and failed check, by name>").
void readParamsOrThrow(const ros::NodeHandle& pnh, core::ParamTable& table, const std::string& who);

}  // namespace sign_hand
