# Multi-process tests of the services (issue 7, "Tests"): each test starts the stage executables
# as child processes (service_processes.h) on its own DDS domain (listed in tests/CMakeLists.txt),
# loopback UDP only. Labels: "pipeline" on all of them, "heavy" on the 200-request scale-out test
# and the 300-request chaos test (ctest -LE heavy skips them); they count as 2 processors for ctest -j.
find_package(nlohmann_json 3 REQUIRED)

function(gbc_add_pipeline_test name domain)
  gbc_add_test(${name} SOURCES ${name}.cpp LIBS gbc_services nlohmann_json::nlohmann_json DDS_DOMAIN ${domain})
  target_compile_definitions(${name} PRIVATE
    GBC_CLI_PATH="$<TARGET_FILE:gbc>"
    GBC_SEGMENTER_PATH="$<TARGET_FILE:gbc-segmenter>"
    GBC_FITTER_PATH="$<TARGET_FILE:gbc-fitter>"
    GBC_CLASSIFIER_PATH="$<TARGET_FILE:gbc-classifier>"
    GBC_PLANNER_PATH="$<TARGET_FILE:gbc-planner>")
  add_dependencies(${name} gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)
endfunction()

gbc_add_pipeline_test(pipeline_equivalence_test 60)
gbc_add_pipeline_test(pipeline_bad_input_test 61)
gbc_add_pipeline_test(pipeline_scale_out_test 62)
gbc_add_pipeline_test(pipeline_late_start_test 63)
gbc_add_pipeline_test(pipeline_replay_test 64)
gbc_add_pipeline_test(pipeline_restart_test 68)
gbc_add_pipeline_test(pipeline_chaos_test 69)
gbc_add_pipeline_test(pipeline_missing_input_test 72)

# Properties of the discovered tests (gtest_discover_tests lists them in <target>_TESTS when ctest
# reads its include file, which comes before this one in TEST_INCLUDE_FILES).
set(_labels_file "${CMAKE_CURRENT_BINARY_DIR}/pipeline_test_properties.cmake")
file(WRITE "${_labels_file}" [=[
foreach(_t IN LISTS pipeline_equivalence_test_TESTS pipeline_bad_input_test_TESTS pipeline_late_start_test_TESTS
                    pipeline_replay_test_TESTS pipeline_restart_test_TESTS pipeline_missing_input_test_TESTS)
  set_tests_properties("${_t}" PROPERTIES LABELS "services;pipeline" TIMEOUT 300)
endforeach()
foreach(_t IN LISTS pipeline_scale_out_test_TESTS pipeline_chaos_test_TESTS)
  set_tests_properties("${_t}" PROPERTIES LABELS "services;pipeline;heavy" TIMEOUT 400 PROCESSORS 2)
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_file}")
