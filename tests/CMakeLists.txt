include(GoogleTest)

# DDS domain ids of tests that start participants: one per test executable, all <= 100, so
# tests running in parallel (ctest -j) never see each other. Taken so far:
#   10  tests/idl/mesh_request_dds_test
#   40  tests/services/dds/endpoint_qos_test
#   41  tests/services/dds/recording_test
#   60  tests/services/pipeline/pipeline_equivalence_test
#   61  tests/services/pipeline/pipeline_bad_input_test
#   62  tests/services/pipeline/pipeline_scale_out_test
#   63  tests/services/pipeline/pipeline_late_start_test
#   64  tests/services/pipeline/pipeline_replay_test
#   65  tests/services/security/security_access_test
#   66  tests/services/security/security_start_test
#   67  tests/services/security/secure_pipeline_test
#   68  tests/services/pipeline/pipeline_restart_test
#   69  tests/services/pipeline/pipeline_chaos_test
#   70  tests/interop/interop_cyclone_test
#   71  tests/deploy/multihost_test (its hosts are network namespaces of their own)
#   72  tests/services/pipeline/pipeline_missing_input_test
#   90, 91, 92  tests/services/bench/bench_services (a bench, not a ctest; its default, soak and load domains)
#   93, 94  tests/services/security/bench_security (a bench: its unsecured and secured pipelines)
set(GBC_TEST_DDS_PROFILES "${CMAKE_CURRENT_SOURCE_DIR}/dds/loopback_profiles.xml")

# gbc_add_test(NAME SOURCES... [LIBS ...] [DDS_DOMAIN N]): one GoogleTest executable registered
# with ctest. With DDS_DOMAIN the test gets GBC_TEST_DOMAIN=N and a main() that selects the
# loopback-only profiles file with SKIP_DEFAULT_XML_FILE=1 (dds/dds_test_main.cpp).
function(gbc_add_test name)
  cmake_parse_arguments(ARG "" "DDS_DOMAIN" "SOURCES;LIBS" ${ARGN})
  if(DEFINED ARG_DDS_DOMAIN)
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/dds/dds_test_main.cpp)
    target_link_libraries(${name} PRIVATE GTest::gtest)
    target_compile_definitions(${name} PRIVATE
      GBC_TEST_DOMAIN=${ARG_DDS_DOMAIN}
      GBC_TEST_DDS_PROFILES="${GBC_TEST_DDS_PROFILES}")
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE gbc_common gbc_warnings ${ARG_LIBS})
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
add_subdirectory(interop)
add_subdirectory(deploy)
add_subdirectory(fuzz)
