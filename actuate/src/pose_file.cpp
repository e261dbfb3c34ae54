#include "sign_hand/actuate/pose_file.h"

#include <set>

#include "yaml_table.h"

namespace sign_hand::actuate {
namespace {

PoseFile readPoses(const YAML::Node& root, const std::string& source) {
  using namespace yaml_table;
  PoseFile out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) fail(source, root, "expected the maps hand: and wrist:");
  for (const auto& section : root) {
    const std::string name = keyText(source, section.first, "top-level key");
    JointGroup group;
    if (name == "hand")
      group = JointGroup::kHand;
    else if (name == "wrist")
      group = JointGroup::kWrist;
    else
      fail(source, section.first, "unknown top-level key '" + name + "' (expected hand or wrist)");
    auto& table = group == JointGroup::kHand ? out.hand : out.wrist;
    if (!table.empty()) fail(source, section.first, "'" + name + "' given twice");
    if (section.second.IsNull()) continue;
    if (!section.second.IsMap())
      fail(source, section.second, "'" + name + "' must be a map of label: targets");
    const std::size_t expected = static_cast<std::size_t>(jointCount(group));
    std::set<std::string> seen;
    for (const auto& entry : section.second) {
      const std::string label = keyText(source, entry.first, "label");
      const std::string key = name + " '" + label + "'";
      if (!seen.insert(label).second) fail(source, entry.first, key + " given twice");
      std::vector<double> targets = unitTargets(source, entry.second, key);
      if (targets.size() != expected)
        fail(source, entry.second,
             key + ": " + std::to_string(targets.size()) + " values, the " + name + " needs " +
                 std::to_string(expected));
      table[label] = std::move(targets);
    }
  }
  return out;
}

}  // namespace

PoseFile parsePoseFile(const std::string& text, const std::string& source) {
  return readPoses(yaml_table::parseText(text, source), source);
}

PoseFile readPoseFile(const std::string& path) {
  return readPoses(yaml_table::loadFile(path), path);
}

}  // namespace sign_hand::actuate
