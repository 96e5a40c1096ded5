#include "config/stage_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config/fit_options_yaml.h"
#include "config/segmenter_options_yaml.h"
#include "config/yaml_fields.h"

namespace gbc {

namespace {

using config_yaml::FieldReader;

template <class Visitor, class Config>
void classifier_fields(Visitor& v, Config& c) {
  v.path("model", c.model);
}

}  // namespace

StageConfig parse_stage_config(const std::string& yaml, const std::string& base_dir, const std::string& source) {
  const std::string prefix = "config " + source + ": ";
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(prefix + "not valid YAML: " + e.what());
  }
  StageConfig config;
  try {
    FieldReader top(root, "", base_dir);
    const YAML::Node& r = root;
    // Each section is declared to `top` (so finish() knows it) and read by its own loader.
    if (top.has("segmenter")) config.segmenter = load_segmenter_options(r["segmenter"], "segmenter");
    if (top.has("fitter")) config.fitter = load_fit_options(r["fitter"], "fitter");
    auto classifier = top.child("classifier");
    classifier_fields(classifier, config.classifier);
    classifier.finish();
    if (top.has("planner")) config.planner = load_plan_options(r["planner"], base_dir, "planner");
    top.finish();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(prefix + e.what());
  }
  return config;
}

StageConfig load_stage_config(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error("config " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw std::runtime_error("config " + path + ": is a directory, not a file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("config " + path + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_stage_config(text.str(), fs::path(path).parent_path().string(), path);
}

std::string describe(const StageConfig& config) {
  YAML::Node root(YAML::NodeType::Map);
  root["segmenter"] = segmenter_options_to_yaml(config.segmenter);
  root["fitter"] = fit_options_to_yaml(config.fitter);
  config_yaml::FieldWriter classifier(YAML::Node(YAML::NodeType::Map));
  classifier_fields(classifier, config.classifier);
  root["classifier"] = classifier.node();
  root["planner"] = plan_options_to_yaml(config.planner);
  YAML::Emitter out;
  out << YAML::Comment("gbc effective configuration: every key (common/config/gbc_defaults.yaml documents them)")
      << YAML::Newline << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace gbc
