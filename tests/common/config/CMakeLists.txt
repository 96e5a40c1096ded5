# Tests of common/config (explicit lists): the YAML loaders of the stages' options.
gbc_add_test(yaml_fields_test SOURCES yaml_fields_test.cpp LIBS yaml-cpp)
gbc_add_test(segmenter_options_yaml_test SOURCES segmenter_options_yaml_test.cpp LIBS yaml-cpp)
gbc_add_test(fit_options_yaml_test SOURCES fit_options_yaml_test.cpp LIBS yaml-cpp)
gbc_add_test(plan_options_yaml_test SOURCES plan_options_yaml_test.cpp LIBS yaml-cpp)
target_compile_definitions(plan_options_yaml_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gbc_add_test(stage_config_test SOURCES stage_config_test.cpp LIBS yaml-cpp)
target_compile_definitions(stage_config_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
