include(GoogleTest)

# gbc_add_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable registered with ctest.
function(gbc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gbc_common gbc_warnings GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    GBC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    GBC_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# gbc_add_bench(NAME SOURCES... [LIBS ...]): a benchmark executable (prints a table; not a ctest test).
function(gbc_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gbc_common gbc_warnings benchmark::benchmark ${ARG_LIBS})
endfunction()

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(services)
