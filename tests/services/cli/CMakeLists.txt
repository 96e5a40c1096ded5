# Tests of services/cli: the gbc executable run as a user would.
find_package(nlohmann_json 3 REQUIRED)
gbc_add_test(gbc_cli_test SOURCES gbc_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(gbc_cli_test PRIVATE GBC_CLI_PATH="$<TARGET_FILE:gbc>")
add_dependencies(gbc_cli_test gbc)
gbc_add_test(gbc_plan_test SOURCES gbc_plan_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(gbc_plan_test PRIVATE GBC_CLI_PATH="$<TARGET_FILE:gbc>"
  GBC_DEFAULT_HANDLE_MODEL="${PROJECT_SOURCE_DIR}/common/classify/model/handle_model.yml"
  GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gbc_plan_test gbc)
