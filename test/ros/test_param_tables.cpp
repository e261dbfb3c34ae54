// Every node's parameter table against its config/*.yaml: the same keys, and every default in
// the file equal to the table's, so defaults live in one place (the tables) and the YAML only
// documents them. Also the table's own behaviour: checks by name, restoring defaults.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <string>

#include "sign_hand/actuate/motor_channel.h"
#include "sign_hand/ros/classifier_params.h"
#include "sign_hand/ros/enrol_params.h"
#include "sign_hand/ros/leap_motion_params.h"
#include "sign_hand/ros/recorder_params.h"

using namespace sign_hand;
using core::ParamTable;
using core::ParamValue;

namespace {

std::string sourcePath(const std::string& relative) {
  return std::string(SIGN_HAND_SOURCE_DIR) + "/" + relative;
}

// A YAML scalar (or list of scalars) as the table's type for `like`.
ParamValue fromYaml(const YAML::Node& node, const ParamValue& like) {
  if (std::holds_alternative<bool>(like)) return node.as<bool>();
  if (std::holds_alternative<int>(like)) return node.as<int>();
  if (std::holds_alternative<double>(like)) return node.as<double>();
  if (std::holds_alternative<std::string>(like)) return node.as<std::string>();
  if (node.IsSequence()) return node.as<core::WordList>();
  core::WordList list;  // "0 1 2" -> {0, 1, 2}, as the node reads it
  std::istringstream words(node.as<std::string>());
  for (std::string w; words >> w;) list.push_back(w);
  return list;
}

// Keys equal, each YAML value of the table's type and equal to its default.
void expectFileMatches(const std::string& file, const ParamTable& table) {
  SCOPED_TRACE(file);
  const YAML::Node yaml = YAML::LoadFile(sourcePath(file));
  ASSERT_TRUE(yaml.IsMap());
  std::set<std::string> in_file, in_table;
  for (const auto& kv : yaml) in_file.insert(kv.first.as<std::string>());
  for (const core::ParamSpec& s : table) in_table.insert(s.name);
  for (const std::string& ns : table.namespaces()) in_file.erase(ns);
  EXPECT_EQ(in_file, in_table);
  for (const core::ParamSpec& s : table) {
    if (!yaml[s.name]) continue;
    ParamValue v;
    try {
      v = fromYaml(yaml[s.name], s.default_value);
    } catch (const YAML::Exception& e) {
      ADD_FAILURE() << s.name << ": not of the table's type: " << e.what();
      continue;
    }
    EXPECT_TRUE(core::sameParamValue(v, s.default_value))
        << s.name << ": file " << core::formatParamValue(v) << ", table "
        << core::formatParamValue(s.default_value);
    if (s.doc.find("required") == std::string::npos) {  // a required one has no usable default
      EXPECT_EQ(s.why(), "") << s.name << ": the default fails its own check";
    }
  }
}

}  // namespace

TEST(ParamTables, ClassifierYamlIsTheTable) {
  ClassifierNodeConfig c;
  expectFileMatches("config/classifier.yaml", c.params());
}

TEST(ParamTables, MotorYamlsAreTheTables) {
  actuate::MotorNodeConfig hand = actuate::MotorNodeConfig::defaults(actuate::JointGroup::kHand);
  actuate::MotorNodeConfig wrist = actuate::MotorNodeConfig::defaults(actuate::JointGroup::kWrist);
  expectFileMatches("config/hand_motor.yaml", hand.params());
  expectFileMatches("config/wrist_motor.yaml", wrist.params());
}

TEST(ParamTables, LeapMotionYamlIsTheTable) {
  LeapMotionNodeConfig c;
  expectFileMatches("config/leap_motion.yaml", c.params());
}

TEST(ParamTables, RecorderYamlIsTheTable) {
  RecorderNodeConfig c;
  expectFileMatches("config/recorder.yaml", c.params());
}

TEST(ParamTables, EnrolYamlIsTheTable) {
  EnrolNodeConfig c;
  expectFileMatches("config/enrol.yaml", c.params());
}

TEST(ParamTables, BadValuesFailByName) {
  ClassifierNodeConfig c;
  ParamTable t = c.params();
  EXPECT_TRUE(t.validate().empty());
  c.spotter.duration_step_s = 0.0;  // the old symptom: "cannot use gesture model", retried
  c.recogniser.debounce.min_fraction = 1.5;
  const std::vector<std::string> errors = t.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "~debounce_min_fraction = 1.5: must be within [0, 1]");
  EXPECT_EQ(errors[1], "~gesture_duration_step = 0: must be > 0");
  c.spotter.duration_step_s = 0.4;
  c.recogniser.debounce.min_fraction = 0.75;
  c.spotter.max_duration_s = 2.0;  // below the minimum: a rule over two parameters
  ASSERT_EQ(t.validate().size(), 1u);
  EXPECT_NE(t.validate()[0].find("~gesture_max_duration"), std::string::npos);
}

TEST(ParamTables, KnowsItsKeysAndNamespaces) {
  actuate::MotorNodeConfig hand = actuate::MotorNodeConfig::defaults(actuate::JointGroup::kHand);
  const ParamTable t = hand.params();
  EXPECT_TRUE(t.knows("port"));
  EXPECT_TRUE(t.knows("poses_file"));  // the pose and trajectory tables are files, not parameters
  EXPECT_FALSE(t.knows("poses/hand/A"));
  EXPECT_FALSE(t.knows("prot"));
  EXPECT_FALSE(t.knows("port/x"));
  ClassifierNodeConfig c;
  EXPECT_FALSE(c.params().knows("static_max_sped"));
  // A namespace the table allows: every key below it is known, nothing beside it.
  double x = 0.0;
  ParamTable ns;
  ns.add("x", &x, "a number").allowNamespace("tree", "a parameter tree");
  EXPECT_TRUE(ns.knows("tree"));
  EXPECT_TRUE(ns.knows("tree/a/b"));
  EXPECT_FALSE(ns.knows("treetop"));
}

TEST(ParamTables, RestoreInvalidKeepsTheRest) {
  actuate::MotorNodeConfig hand = actuate::MotorNodeConfig::defaults(actuate::JointGroup::kHand);
  ParamTable t = hand.params();
  hand.trajectory_rate = -5.0;
  hand.baud_rate = 57600;
  const std::vector<std::string> w = t.restoreInvalid();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "~trajectory_rate = -5: must be > 0; using 50");
  EXPECT_EQ(hand.trajectory_rate, 50.0);
  EXPECT_EQ(hand.baud_rate, 57600);
}

TEST(ParamTables, NamesAreUnique) {
  int x = 0, y = 0;
  ParamTable t;
  t.add("a", &x, "");
  EXPECT_THROW(t.add("a", &y, ""), std::logic_error);
}
