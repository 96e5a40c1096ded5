# Sources of common/config (explicit list): YAML loaders of the stages' options (the services'
# and `gbc plan`'s configuration files; gbc_defaults.yaml documents every key). The headers take
# YAML::Node, so yaml-cpp is public.
find_package(yaml-cpp REQUIRED)
target_sources(gbc_common PRIVATE
  yaml_fields.cpp
  segmenter_options_yaml.cpp
  fit_options_yaml.cpp
  plan_options_yaml.cpp
  stage_config.cpp
)
target_link_libraries(gbc_common PUBLIC yaml-cpp)
