#include "sign_hand/sim/gesture_library.h"

#include <map>
#include <stdexcept>

namespace sign_hand::sim {
namespace {

// Extremes of the rotation gestures; subjects reach 35-50 deg (GesturePerformance).
constexpr double kRoll = 45.0;

GestureSpec shapeChange(const std::string& name, const std::string& description,
                        const std::string& shape) {
  // Leave the open hand, hold the target shape briefly, come back.
  return {name,
          description,
          false,
          {{0.0, "5", 0.0}, {0.42, shape, 0.0}, {0.58, shape, 0.0}, {1.0, "5", 0.0}}};
}

GestureSpec roll(const std::string& name, const std::string& description,
                 const std::string& shape) {
  return {name,
          description,
          true,
          {{0.0, shape, 0.0}, {0.3, shape, -kRoll}, {0.7, shape, kRoll}, {1.0, shape, 0.0}}};
}

std::string joinNames() {
  std::string s;
  for (const auto& n : gestureNames()) s += (s.empty() ? "" : " ") + n;
  return s;
}

const std::map<std::string, GestureSpec>& library() {
  static const std::map<std::string, GestureSpec> kLibrary = [] {
    std::map<std::string, GestureSpec> m;
    auto add = [&m](GestureSpec g) { m[g.name] = std::move(g); };
    add(shapeChange("grab", "open hand closes to a fist (A) and opens again", "A"));
    add(shapeChange("click", "open hand, the index bends a little and straightens", "click"));
    add(shapeChange("one", "open hand to 1 (index only) and back", "1"));
    add(shapeChange("four", "open hand, the thumb folds across the palm (4) and reopens", "4"));
    // The thumb is held out to the side throughout, which is what tells come from grab.
    add({"come",
         "thumb held out, the four fingers close and extend again",
         false,
         {{0.0, "open_thumb_out", 0.0},
          {0.42, "fist_thumb_out", 0.0},
          {0.58, "fist_thumb_out", 0.0},
          {1.0, "open_thumb_out", 0.0}}});
    add(roll("no", "open hand (5), wrist rolls -45 then +45 deg and back", "5"));
    add(roll("good", "Y handshape, wrist rolls -45 then +45 deg and back", "Y"));
    add(roll("ok", "9 handshape (thumb on index), wrist rolls -45 then +45 deg and back", "9"));
    add(roll("L", "L handshape, wrist rolls -45 then +45 deg and back", "L"));
    add(roll("love", "ILY handshape (thumb, index, pinky), wrist rolls -45 then +45 deg and back",
             "ILY"));
    return m;
  }();
  return kLibrary;
}

FingerTarget fingerTarget(double spread, double mcp, double pip) { return {spread, mcp, pip}; }

ThumbTarget thumbAngles(double abd, double flex, double mcp, double ip) {
  ThumbTarget t;
  t.goal = ThumbTarget::Goal::kAngles;
  t.angles_deg = {abd, flex, mcp, ip};
  return t;
}

const std::map<std::string, PostureSpec>& extraShapes() {
  static const std::map<std::string, PostureSpec> kShapes = [] {
    std::map<std::string, PostureSpec> m;
    const PostureSpec& five = postureSpec(Mode::kHri, "5");
    PostureSpec click = five;
    click.label = "click";
    click.description = "5 with the index a little bent (a mouse click)";
    click.fingers[0] = fingerTarget(6, 32, 38);
    m[click.label] = click;

    PostureSpec open = five;
    open.label = "open_thumb_out";
    open.description = "5 with the thumb held out to the side (as in L)";
    open.thumb = thumbAngles(5, -28, 0, 0);
    m[open.label] = open;

    PostureSpec come = open;
    come.label = "fist_thumb_out";
    come.description = "four fingers closed, thumb held out to the side";
    for (auto& f : come.fingers) f = fingerTarget(0, 80, 100);
    m[come.label] = come;

    PostureSpec ily;
    ily.label = "ILY";
    ily.description = "thumb, index and pinky extended (I love you)";
    ily.fingers = {fingerTarget(6, 4, 6), fingerTarget(0, 80, 100), fingerTarget(0, 80, 100),
                   fingerTarget(-15, 4, 6)};
    ily.thumb = thumbAngles(5, -28, 0, 0);  // as in L and Y
    m[ily.label] = ily;
    return m;
  }();
  return kShapes;
}

}  // namespace

const std::vector<std::string>& gestureNames() {
  static const std::vector<std::string> kNames = {"grab", "click", "one", "four", "come",
                                                  "no",   "good",  "ok",  "L",    "love"};
  return kNames;
}

bool isGesture(const std::string& name) { return library().count(name) > 0; }

const GestureSpec& gestureSpec(const std::string& name) {
  const auto it = library().find(name);
  if (it == library().end())
    throw std::invalid_argument("unknown gesture '" + name + "' (known: " + joinNames() + ")");
  return it->second;
}

const PostureSpec& gestureHandshape(const std::string& shape) {
  const auto it = extraShapes().find(shape);
  if (it != extraShapes().end()) return it->second;
  return postureSpec(Mode::kHri, shape);  // throws naming the postures
}

}  // namespace sign_hand::sim
