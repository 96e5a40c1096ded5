# gbc: the command-line front end (inspect, generate; later segment, fit, plan, submit, watch).
add_executable(gbc
  gbc_main.cpp
  command_line.cpp
  inspect_command.cpp
  generate_command.cpp
  segment_options.cpp
  segment_command.cpp
  eval_seg_command.cpp
  fit_command.cpp
  train_command.cpp
  handle_command.cpp
  eval_handle_command.cpp
  plan_command.cpp
)
target_include_directories(gbc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(gbc PRIVATE gbc_common gbc_warnings nlohmann_json::nlohmann_json)
# The handle model `gbc handle` / `gbc eval-handle` load when --model is not given.
target_compile_definitions(gbc PRIVATE
  GBC_DEFAULT_HANDLE_MODEL="${PROJECT_SOURCE_DIR}/common/classify/model/handle_model.yml")
