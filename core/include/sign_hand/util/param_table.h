// One table per node of its private parameters: name, the field it sets, its default, the check
// its value must pass and a one-line doc. The node reads the table with one loop (sign_hand/ros/
// param_reader.h), the gtests check config/<node>.yaml against it (same keys, same defaults),
// and adding a parameter is one add() line. ROS-free: the table only knows fields and values.
//
//   ClassifierNodeConfig c;          // member initialisers are the defaults
//   ParamTable t;
//   t.add("static_max_speed", &c.gate.max_speed, "m/s: the static gate", positive());
//   readParams(pnh, t, "classifier");  // ROS: sets every field, warns on unknown keys
//   for (const std::string& e : t.validate()) ...  // "~static_max_speed = -1: must be > 0"
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <variant>
#include <vector>

namespace sign_hand::core {

// A parameter's value as YAML and the parameter server carry it. A word list is a YAML list
// of strings or one space-separated string ("0 1 2", which keeps YAML from reading numbers).
using WordList = std::vector<std::string>;
using ParamValue = std::variant<bool, int, double, std::string, WordList>;
// The field a parameter sets (its type is the parameter's type).
using ParamField = std::variant<bool*, int*, double*, std::string*, WordList*>;
// "" when the value is acceptable, else why not ("must be > 0").
using ParamCheck = std::function<std::string(const ParamValue&)>;

struct ParamSpec {
  std::string name;  // private key, without "~"
  ParamField field;
  ParamValue default_value;
  ParamCheck check;  // empty: any value of the type
  std::string doc;

  ParamValue value() const;       // the field's current value
  void set(const ParamValue& v);  // of the field's type (int -> double converts)
  std::string why() const;        // check(value()), "" when fine
};

class ParamTable {
 public:
  // Adds a parameter whose default is the field's current value (so a config struct's member
  // initialisers are the defaults). Names must be unique (std::logic_error).
  template <class T>
  ParamTable& add(const std::string& name, T* field, const std::string& doc,
                  ParamCheck check = {}) {
    return addSpec(ParamSpec{name, field, ParamValue(*field), std::move(check), doc});
  }
  // A check over several parameters ("gesture_min_duration <= gesture_max_duration"): returns ""
  // or the message; run by validate() after the per-parameter checks.
  ParamTable& addRule(std::function<std::string()> rule);
  // A private namespace the node reads itself (~poses/, ~trajectories/): not reported unknown.
  ParamTable& allowNamespace(const std::string& name, const std::string& doc);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  std::vector<ParamSpec>::const_iterator begin() const { return specs_.begin(); }
  std::vector<ParamSpec>::const_iterator end() const { return specs_.end(); }
  std::vector<ParamSpec>::iterator begin() { return specs_.begin(); }
  std::vector<ParamSpec>::iterator end() { return specs_.end(); }
  const ParamSpec* find(const std::string& name) const;
  ParamSpec* find(const std::string& name);
  const std::vector<std::string>& namespaces() const { return namespaces_; }
  // Whether `name` (a private key relative to the node, "a" or "a/b") is the table's.
  bool knows(const std::string& name) const;

  // One message per bad value, by name: "~retries = -2: must be >= 0".
  std::vector<std::string> validate() const;
  // validate(), then every failing parameter is set back to its default (what the motor nodes
  // do: they keep running); the messages say so.
  std::vector<std::string> restoreInvalid();

 private:
  ParamTable& addSpec(ParamSpec spec);
  std::vector<ParamSpec> specs_;
  std::vector<std::function<std::string()>> rules_;
  std::vector<std::string> namespaces_;
};

// "0.01", "true", "/dev/ttyACM0" (strings unquoted), "0 1 2" (word lists), for messages.
std::string formatParamValue(const ParamValue& value);
// Whether two values are equal, an int and a double comparing by number.
bool sameParamValue(const ParamValue& a, const ParamValue& b);

// Checks for add().
ParamCheck positive();                                       // > 0 (finite)
ParamCheck nonNegative();                                    // >= 0 (finite)
ParamCheck atLeast(double min);                              // >= min
ParamCheck inRange(double min, double max);                  // within [min, max]
ParamCheck negativeOrInRange(double min, double max);        // < 0 (unset) or within [min, max]
ParamCheck notEmpty();                                       // a non-empty string
ParamCheck oneOf(std::initializer_list<const char*> words);  // a string among these

}  // namespace sign_hand::core
