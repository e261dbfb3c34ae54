#include "yaml_table.h"

#include <cmath>
#include <cstdio>

#include "sign_hand/util/regular_file.h"

namespace sign_hand::actuate::yaml_table {

std::string where(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void fail(const std::string& source, const YAML::Node& node, const std::string& why) {
  throw TableFileError(where(source, node) + ": " + why);
}

namespace {

std::string parserMessage(const std::string& source, const YAML::Exception& e) {
  if (e.mark.is_null()) return source + ": " + e.msg;
  return source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
         ": " + e.msg;
}

}  // namespace

YAML::Node parseText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TableFileError(parserMessage(source, e));
  }
}

YAML::Node loadFile(const std::string& path) {
  // stat() first: yaml-cpp would block on a FIFO and read a directory as an empty table.
  if (const std::string problem = core::regularFileProblem(path); !problem.empty())
    throw TableFileError(path + ": cannot open: " + problem);
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw TableFileError(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw TableFileError(parserMessage(path, e));
  }
}

std::string keyText(const std::string& source, const YAML::Node& key, const std::string& what) {
  if (!key.IsScalar() || key.Scalar().empty()) fail(source, key, "empty or non-text " + what);
  return key.Scalar();
}

double finiteNumber(const std::string& source, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(source, node, key + ": expected a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v))
    fail(source, node, key + ": '" + node.Scalar() + "' is not a number");
  if (!std::isfinite(v)) fail(source, node, key + ": " + node.Scalar() + " is not finite");
  return v;
}

std::vector<double> unitTargets(const std::string& source, const YAML::Node& node,
                                const std::string& key) {
  std::vector<YAML::Node> items;
  if (node.IsSequence())
    for (const YAML::Node& item : node) items.push_back(item);
  else if (node.IsScalar())
    items.push_back(node);
  else
    fail(source, node, key + ": expected a number or a list of numbers");
  std::vector<double> out;
  for (const YAML::Node& item : items) {
    const double v = finiteNumber(source, item, key);
    if (v < 0.0 || v > 1.0) fail(source, item, key + ": " + item.Scalar() + " is outside [0,1]");
    out.push_back(v);
  }
  return out;
}

}  // namespace sign_hand::actuate::yaml_table
