#include "sign_hand/actuate/trajectory_file.h"

#include <set>

#include "yaml_table.h"

namespace sign_hand::actuate {
namespace {

KeyframeSpec readKeyframe(const YAML::Node& node, const std::string& source,
                          const std::string& key) {
  using namespace yaml_table;
  if (!node.IsMap()) fail(source, node, key + ": expected a map {time, pose | targets}");
  KeyframeSpec spec;
  bool has_time = false;
  for (const auto& field : node) {
    const std::string name = keyText(source, field.first, "keyframe key");
    if (name == "time") {
      spec.time = finiteNumber(source, field.second, key + " time");
      if (spec.time < 0.0) fail(source, field.second, key + " time: must be >= 0");
      has_time = true;
    } else if (name == "pose") {
      if (!field.second.IsScalar() || field.second.Scalar().empty())
        fail(source, field.second, key + " pose: expected a pose label");
      spec.pose = field.second.Scalar();
    } else if (name == "targets") {
      spec.targets = unitTargets(source, field.second, key + " targets");
      if (spec.targets.empty()) fail(source, field.second, key + " targets: empty");
    } else {
      fail(source, field.first,
           key + ": unknown key '" + name + "' (expected time, pose, targets)");
    }
  }
  if (!has_time) fail(source, node, key + ": no time");
  if (spec.pose.empty() == spec.targets.empty())
    fail(source, node, key + ": give either a pose or targets");
  return spec;
}

TrajectoryFile readTrajectories(const YAML::Node& root, const std::string& source) {
  using namespace yaml_table;
  TrajectoryFile out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) fail(source, root, "expected a map of gesture: {hand, wrist}");
  std::set<std::string> seen;
  for (const auto& gesture : root) {
    const std::string name = keyText(source, gesture.first, "gesture name");
    if (!seen.insert(name).second)
      fail(source, gesture.first, "gesture '" + name + "' given twice");
    out.gestures.push_back(name);
    if (!gesture.second.IsMap())
      fail(source, gesture.second, "gesture '" + name + "': expected a map of hand: and/or wrist:");
    for (const auto& group : gesture.second) {
      const std::string g = keyText(source, group.first, "joint group");
      if (g != "hand" && g != "wrist")
        fail(source, group.first,
             "gesture '" + name + "': unknown key '" + g + "' (expected hand or wrist)");
      const std::string key = "gesture '" + name + "' " + g;
      TrajectorySpecs& specs = g == "hand" ? out.hand : out.wrist;
      if (specs.count(name)) fail(source, group.first, key + " given twice");
      if (!group.second.IsSequence() || group.second.size() == 0)
        fail(source, group.second, key + ": expected a list of keyframes");
      std::vector<KeyframeSpec> keyframes;
      for (std::size_t k = 0; k < group.second.size(); ++k)
        keyframes.push_back(
            readKeyframe(group.second[k], source, key + " keyframe " + std::to_string(k)));
      specs[name] = std::move(keyframes);
    }
  }
  return out;
}

}  // namespace

TrajectoryFile parseTrajectoryFile(const std::string& text, const std::string& source) {
  return readTrajectories(yaml_table::parseText(text, source), source);
}

TrajectoryFile readTrajectoryFile(const std::string& path) {
  return readTrajectories(yaml_table::loadFile(path), path);
}

}  // namespace sign_hand::actuate
