#include "grasp/hand_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gbc {

namespace {

[[noreturn]] void bad(const std::string& source, const std::string& field, const std::string& what) {
  throw std::invalid_argument("hand model " + source + ": " + field + " " + what);
}

std::string show(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& source,
               const std::string& prefix) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) bad(source, prefix + key, "is not a known key");
  }
}

double read_number(const YAML::Node& node, const std::string& source, const std::string& field) {
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    bad(source, field, "must be a number, got " + show(node));
  }
  if (!std::isfinite(v)) bad(source, field, "must be finite, got " + show(node));
  return v;
}

Eigen::Vector3d read_point(const YAML::Node& node, const std::string& source, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) bad(source, field, "must be a list [x, y, z] of 3 numbers, got " + show(node));
  Eigen::Vector3d p;
  for (std::size_t i = 0; i < 3; ++i) p(static_cast<Eigen::Index>(i)) = read_number(node[i], source, field + "[" + std::to_string(i) + "]");
  return p;
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

void check_hand_model(const HandModel& h) {
  const std::string source = "'" + h.name + "'";
  if (h.fingers.size() < 4) bad(source, "fingers", "must list at least 4 fingers, got " + std::to_string(h.fingers.size()));
  if (!(h.finger_width >= 0.0) || !std::isfinite(h.finger_width)) bad(source, "finger_width", "must be finite and >= 0, got " + num(h.finger_width));
  if (!(h.palm_clearance >= 0.0) || !std::isfinite(h.palm_clearance)) bad(source, "palm_clearance", "must be finite and >= 0, got " + num(h.palm_clearance));
  for (std::size_t i = 0; i < h.fingers.size(); ++i) {
    const FingerModel& f = h.fingers[i];
    const std::string at = "fingers[" + std::to_string(i) + "]";
    if (!(f.reach > 0.0) || !std::isfinite(f.reach)) bad(source, at + ".reach", "must be finite and > 0, got " + num(f.reach));
    if (!f.base.allFinite()) bad(source, at + ".base", "must be finite");
    if (!f.center.allFinite()) bad(source, at + ".center", "must be finite");
  }
}

HandModel parse_hand_model(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    bad(source, "(document)", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) bad(source, "(document)", "must be a map with a 'fingers' list, got " + show(root));
  only_keys(root, {"name", "finger_width", "palm_clearance", "fingers"}, source, "");
  HandModel hand;
  if (root["name"]) hand.name = root["name"].as<std::string>();
  if (root["finger_width"]) hand.finger_width = read_number(root["finger_width"], source, "finger_width");
  if (root["palm_clearance"]) hand.palm_clearance = read_number(root["palm_clearance"], source, "palm_clearance");
  const YAML::Node fingers = root["fingers"];
  if (!fingers) bad(source, "fingers", "is required (a list of fingers, nth last)");
  if (!fingers.IsSequence()) bad(source, "fingers", "must be a list, got " + show(fingers));
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const YAML::Node f = fingers[i];
    const std::string at = "fingers[" + std::to_string(i) + "]";
    if (!f.IsMap()) bad(source, at, "must be a map with base and reach, got " + show(f));
    only_keys(f, {"name", "base", "center", "reach"}, source, at + ".");
    FingerModel finger;
    finger.name = f["name"] ? f["name"].as<std::string>() : "finger" + std::to_string(i);
    if (!f["base"]) bad(source, at + ".base", "is required");
    finger.base = read_point(f["base"], source, at + ".base");
    finger.center = f["center"] ? read_point(f["center"], source, at + ".center") : finger.base;
    if (!f["reach"]) bad(source, at + ".reach", "is required");
    finger.reach = read_number(f["reach"], source, at + ".reach");
    hand.fingers.push_back(finger);
  }
  try {
    check_hand_model(hand);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string prefix = "hand model '" + hand.name + "': ";
    throw std::invalid_argument("hand model " + source + ": " + what.substr(what.find(prefix) == 0 ? prefix.size() : 0));
  }
  return hand;
}

HandModel load_hand_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("hand model " + path + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_hand_model(text.str(), path);
}

}  // namespace gbc
