add_executable(gbc
  gbc_main.cpp
  command_line.cpp
  inspect_command.cpp
  generate_command.cpp
)
target_include_directories(gbc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gbc PRIVATE gbc_common gbc_warnings)
