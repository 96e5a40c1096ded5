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
)
target_include_directories(gbc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(gbc PRIVATE gbc_common gbc_warnings nlohmann_json::nlohmann_json)
