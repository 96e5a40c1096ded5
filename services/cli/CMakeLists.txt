# gbc: the command-line front end (one file per subcommand; gbc_main.cpp lists them).
add_executable(gbc
  gbc_main.cpp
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
  grasp_result_json.cpp
  tool_participant.cpp
  submit_command.cpp
  status_command.cpp
  watch_command.cpp
  record_command.cpp
  replay_command.cpp
)
target_include_directories(gbc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(gbc PRIVATE gbc_services gbc_common gbc_warnings nlohmann_json::nlohmann_json)
# GBC_DEFAULT_HANDLE_MODEL (the model `gbc handle`, `gbc plan`... load without --model) comes with gbc_services.
