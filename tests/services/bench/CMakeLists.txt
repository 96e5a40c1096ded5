# bench_services (issue 7, "Benchmarks (not ctests)"): latency of the four services over the
# in-process pipeline, throughput with 1x and 2x instances per stage, RSS of each service over a
# soak. A benchmark, not a ctest: it prints tables and asserts nothing. It starts the stage
# executables as child processes (tests/services/pipeline/service_processes.h) on its own DDS
# domain (--domain, default 90) with deploy/dds/local.xml (SHM + loopback) unless --profiles.
gbc_add_bench(bench_services SOURCES bench_services.cpp LIBS gbc_services GTest::gtest)
target_include_directories(bench_services PRIVATE ${PROJECT_SOURCE_DIR}/tests/services/pipeline)
target_compile_definitions(bench_services PRIVATE
  GBC_CLI_PATH="$<TARGET_FILE:gbc>"
  GBC_SEGMENTER_PATH="$<TARGET_FILE:gbc-segmenter>"
  GBC_FITTER_PATH="$<TARGET_FILE:gbc-fitter>"
  GBC_CLASSIFIER_PATH="$<TARGET_FILE:gbc-classifier>"
  GBC_PLANNER_PATH="$<TARGET_FILE:gbc-planner>"
  GBC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  GBC_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  GBC_BENCH_DEFAULT_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/local.xml")
add_dependencies(bench_services gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)
