# DDS Security (issue 8): the check of the security files (participant_security_test, no DDS),
# access control between processes (security_access_test, domain 65; its participants are
# security_probe processes), services and tools refusing bad files at start (security_start_test,
# domain 66), the secured pipeline (secure_pipeline_test, domain 67), the stalled-handshake watch
# (handshake_watch_test, no DDS) and secured participants healing stalled handshakes by
# themselves (handshake_recovery_test, domain 95). Every test makes its own
# identities with deploy/security/make-identities.sh into a scratch directory under /tmp.
# bench_security (not a ctest) prints the latency cost of --secure.
find_package(nlohmann_json 3 REQUIRED)
set(GBC_MAKE_IDENTITIES "${PROJECT_SOURCE_DIR}/deploy/security/make-identities.sh")

add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE gbc_services gbc_warnings)

gbc_add_test(participant_security_test SOURCES participant_security_test.cpp LIBS gbc_services)
gbc_add_test(handshake_watch_test SOURCES handshake_watch_test.cpp LIBS gbc_services)
target_compile_definitions(participant_security_test PRIVATE GBC_MAKE_IDENTITIES="${GBC_MAKE_IDENTITIES}")

function(gbc_add_security_test name domain)
  gbc_add_test(${name} SOURCES ${name}.cpp LIBS gbc_services nlohmann_json::nlohmann_json DDS_DOMAIN ${domain})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/services/pipeline)
  target_compile_definitions(${name} PRIVATE
    GBC_MAKE_IDENTITIES="${GBC_MAKE_IDENTITIES}"
    GBC_SECURITY_PROBE_PATH="$<TARGET_FILE:security_probe>"
    GBC_CLI_PATH="$<TARGET_FILE:gbc>"
    GBC_SEGMENTER_PATH="$<TARGET_FILE:gbc-segmenter>"
    GBC_FITTER_PATH="$<TARGET_FILE:gbc-fitter>"
    GBC_CLASSIFIER_PATH="$<TARGET_FILE:gbc-classifier>"
    GBC_PLANNER_PATH="$<TARGET_FILE:gbc-planner>")
  add_dependencies(${name} security_probe gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)
endfunction()

gbc_add_security_test(security_access_test 65)
gbc_add_security_test(security_start_test 66)
gbc_add_security_test(secure_pipeline_test 67)
gbc_add_security_test(handshake_recovery_test 95)

set(_labels_file "${CMAKE_CURRENT_BINARY_DIR}/security_test_properties.cmake")
file(WRITE "${_labels_file}" [=[
foreach(_t IN LISTS participant_security_test_TESTS security_access_test_TESTS security_start_test_TESTS
                    handshake_watch_test_TESTS handshake_recovery_test_TESTS)
  set_tests_properties("${_t}" PROPERTIES LABELS "services;security" TIMEOUT 180)
endforeach()
# Up to 3 attempts of ~1 min each when Fast DDS leaves a pair unauthenticated (6-10 s otherwise).
foreach(_t IN LISTS secure_pipeline_test_TESTS)
  set_tests_properties("${_t}" PROPERTIES LABELS "services;security;pipeline" TIMEOUT 300)
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_file}")

gbc_add_bench(bench_security SOURCES bench_security.cpp LIBS gbc_services GTest::gtest)
target_include_directories(bench_security PRIVATE ${PROJECT_SOURCE_DIR}/tests/services/pipeline
                                                  ${PROJECT_SOURCE_DIR}/tests/services/security
                                                  ${PROJECT_SOURCE_DIR}/tests/services/bench)
target_compile_definitions(bench_security PRIVATE
  GBC_MAKE_IDENTITIES="${GBC_MAKE_IDENTITIES}"
  GBC_CLI_PATH="$<TARGET_FILE:gbc>"
  GBC_SEGMENTER_PATH="$<TARGET_FILE:gbc-segmenter>"
  GBC_FITTER_PATH="$<TARGET_FILE:gbc-fitter>"
  GBC_CLASSIFIER_PATH="$<TARGET_FILE:gbc-classifier>"
  GBC_PLANNER_PATH="$<TARGET_FILE:gbc-planner>"
  GBC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  GBC_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  GBC_BENCH_DEFAULT_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/local.xml")
add_dependencies(bench_security gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)
