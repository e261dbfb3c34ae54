// yaml-cpp helpers shared by the table readers (pose_file.cpp, trajectory_file.cpp): loading
// with file:line:column errors, and the checked conversions. Private to the library, so that
// no public header includes yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "sign_hand/actuate/table_file.h"

namespace sign_hand::actuate::yaml_table {

// "source:line:column" of a node (1-based), or just "source" when the node has no mark.
std::string where(const std::string& source, const YAML::Node& node);
[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& why);

// Loads YAML text or a file; a syntax error names file:line:column. An empty document is null.
YAML::Node parseText(const std::string& text, const std::string& source);
YAML::Node loadFile(const std::string& path);

// A map key as text (quoted or not: `1:` gives "1"); refuses a null, empty or non-scalar key.
std::string keyText(const std::string& source, const YAML::Node& key, const std::string& what);
// A finite number; `key` names it in the error.
double finiteNumber(const std::string& source, const YAML::Node& node, const std::string& key);
// A number or a list of numbers, each finite and in [0,1].
std::vector<double> unitTargets(const std::string& source, const YAML::Node& node,
                                const std::string& key);

}  // namespace sign_hand::actuate::yaml_table
