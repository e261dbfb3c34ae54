#include "sign_hand/ros/param_reader.h"

#include <ros/console.h>

#include <stdexcept>
#include <type_traits>

namespace sign_hand {
namespace {

const char* typeName(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a number";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a map";
    default:
      return "another type";
  }
}

// The parameter server's value as the field's type; false (why set) when it is another type.
// A double field takes an integer ("rate: 1"), as roscpp's getParam does.
bool convert(XmlRpc::XmlRpcValue& v, core::ParamSpec& spec, std::string* why) {
  return std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        const auto t = v.getType();
        if constexpr (std::is_same_v<T, bool>) {
          if (t == XmlRpc::XmlRpcValue::TypeBoolean) return spec.set(static_cast<bool>(v)), true;
          *why = "expected true or false";
        } else if constexpr (std::is_same_v<T, int>) {
          if (t == XmlRpc::XmlRpcValue::TypeInt) return spec.set(static_cast<int>(v)), true;
          *why = "expected an integer";
        } else if constexpr (std::is_same_v<T, double>) {
          if (t == XmlRpc::XmlRpcValue::TypeDouble) return spec.set(static_cast<double>(v)), true;
          if (t == XmlRpc::XmlRpcValue::TypeInt) return spec.set(static_cast<int>(v)), true;
          *why = "expected a number";
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (t == XmlRpc::XmlRpcValue::TypeString)
            return spec.set(static_cast<std::string>(v)), true;
          *why = "expected a string";
        } else {  // a word list: a list of strings, or one space-separated string
          if (t == XmlRpc::XmlRpcValue::TypeString)
            return spec.set(static_cast<std::string>(v)), true;
          if (t == XmlRpc::XmlRpcValue::TypeArray) {
            core::WordList words;
            for (int i = 0; i < v.size(); ++i) {
              if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
                *why =
                    "expected a list of strings or a space-separated string, got a list "
                    "with " +
                    std::string(typeName(v[i]));
                return false;
              }
              words.push_back(static_cast<std::string>(v[i]));
            }
            return spec.set(words), true;
          }
          *why = "expected a list of strings or a space-separated string";
        }
        if (why->find(", got") == std::string::npos) *why += std::string(", got ") + typeName(v);
        return false;
      },
      spec.field);
}

}  // namespace

ParamReadReport readParams(const ros::NodeHandle& pnh, core::ParamTable& table,
                           const std::string& who) {
  ParamReadReport report;
  for (core::ParamSpec& spec : table) {
    XmlRpc::XmlRpcValue value;
    if (!pnh.getParam(spec.name, value)) continue;  // absent: the default stays
    std::string why;
    if (convert(value, spec, &why)) continue;
    report.wrong_type.push_back(pnh.resolveName(spec.name) + ": " + why);
    spec.set(spec.default_value);
  }
  std::vector<std::string> names;
  const std::string prefix = pnh.getNamespace() + "/";
  if (pnh.getParamNames(names))
    for (const std::string& name : names) {
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string key = name.substr(prefix.size());
      if (!table.knows(key)) report.unknown.push_back(name);
    }
  for (const std::string& m : report.unknown)
    ROS_WARN("%s: unknown parameter %s (ignored; the known ones are in its config/*.yaml)",
             who.c_str(), m.c_str());
  return report;
}

void readParamsOrThrow(const ros::NodeHandle& pnh, core::ParamTable& table,
                       const std::string& who) {
  std::vector<std::string> errors = readParams(pnh, table, who).wrong_type;
  for (std::string& e : table.validate()) errors.push_back(std::move(e));
  if (errors.empty()) return;
  std::string all;
  for (const std::string& e : errors) all += (all.empty() ? "" : "; ") + e;
  throw std::invalid_argument("bad parameters: " + all);
}

}  // namespace sign_hand
