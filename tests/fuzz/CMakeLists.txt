# Fuzzing (issue 8, "bad input at scale"): libFuzzer targets for the mesh intake (one per file
# format) and for every DDS sample type (deserialize, then the service-side work on it).
#
#   gbc_fuzz_entry_points  what each target runs on one input (fuzz_entry_points.h), built with g++ here
#   fuzz_regression_test   ctest: replays regressions/<target>/* and corpus/<target>/* through them
#   make_fuzz_corpus       writes the seeds (corpus/); not a test
#   gbc_fuzz_targets       the libFuzzer executables fuzz_<target>, clang with ASan + UBSan, a
#                          standalone project (clang/) built here when clang++ can link
#                          -fsanitize=fuzzer; ctest runs each for GBC_FUZZ_SECONDS (fuzz_short_<target>)
# Longer runs and what they found: tests/fuzz/README.md.
set(GBC_FUZZ_TARGETS
  mesh_obj mesh_ply mesh_stl mesh_off mesh_gltf mesh_glb
  idl_mesh_request idl_segmented_mesh idl_part_models idl_handle_choice idl_grasp_result idl_service_status)
set(GBC_FUZZ_ENTRY_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_entry_points.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seed_pipeline.cpp)

add_library(gbc_fuzz_entry_points STATIC ${GBC_FUZZ_ENTRY_SOURCES})
target_include_directories(gbc_fuzz_entry_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gbc_fuzz_entry_points PUBLIC gbc_services gbc_common PRIVATE gbc_warnings)
target_compile_definitions(gbc_fuzz_entry_points PUBLIC GBC_FUZZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

gbc_add_test(fuzz_regression_test
  SOURCES fuzz_regression_test.cpp
  LIBS gbc_fuzz_entry_points)

add_executable(make_fuzz_corpus make_fuzz_corpus.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE gbc_fuzz_entry_points gbc_warnings)
target_compile_definitions(make_fuzz_corpus PRIVATE GBC_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# --- the libFuzzer targets (clang) -----------------------------------------------------------------
option(GBC_FUZZ "Build the libFuzzer targets with clang++ and run each briefly in ctest" ON)
set(GBC_FUZZ_SECONDS 8 CACHE STRING "Seconds of fuzzing per target in ctest (fuzz_short_<target>)")
find_program(GBC_FUZZ_CLANGXX NAMES clang++-14 clang++)
set(gbc_fuzz_usable FALSE)
if(GBC_FUZZ AND GBC_FUZZ_CLANGXX)
  # clang++ alone is not enough: libFuzzer's runtime (libclang-rt-14-dev) must be there too.
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/clang-probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(
    COMMAND ${GBC_FUZZ_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp -o ${probe_dir}/probe
    RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_VARIABLE probe_error)
  if(probe_result EQUAL 0)
    set(gbc_fuzz_usable TRUE)
  else()
    message(STATUS "fuzz: ${GBC_FUZZ_CLANGXX} cannot link -fsanitize=fuzzer (${probe_error}); only fuzz_regression_test runs")
  endif()
elseif(GBC_FUZZ)
  message(STATUS "fuzz: no clang++ found; only fuzz_regression_test runs (deploy/install-deps.sh installs clang-14)")
endif()

if(gbc_fuzz_usable)
  include(ExternalProject)
  set(fuzz_bin_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
  get_target_property(idl_include_dir gbc_idl INTERFACE_INCLUDE_DIRECTORIES)  # the generated headers and sources
  string(REPLACE ";" "|" fuzz_targets_arg "${GBC_FUZZ_TARGETS}")
  set(fuzz_launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(fuzz_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  ExternalProject_Add(gbc_fuzz_targets
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
    BINARY_DIR ${fuzz_bin_dir}
    LIST_SEPARATOR |
    CMAKE_ARGS
      -DCMAKE_CXX_COMPILER=${GBC_FUZZ_CLANGXX}
      ${fuzz_launcher}
      -DGBC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DGBC_FUZZ_TARGETS=${fuzz_targets_arg}
      -DGBC_IDL_INCLUDE_DIR=${idl_include_dir}
      -DGBC_SERVICES_LIB=$<TARGET_FILE:gbc_services>
      -DGBC_COMMON_LIB=$<TARGET_FILE:gbc_common>
      -DGBC_IDL_LIB=$<TARGET_FILE:gbc_idl>
      -DGBC_COMMAND_LINE_LIB=$<TARGET_FILE:gbc_command_line>
      -DGBC_VERSION=${PROJECT_VERSION}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON  # its own make decides what is out of date (sources and the g++ libraries it links)
    DEPENDS gbc_services gbc_common gbc_idl gbc_command_line)

  foreach(target IN LISTS GBC_FUZZ_TARGETS)
    # Fuzzes a fresh copy of the seeds under the build tree; the source tree is never written.
    # A fixed libFuzzer seed: the suite must not fail at random on a commit that did not cause it
    # (a random seed found an old PLY bug in an unrelated CI run); longer runs with fresh seeds
    # are run_fuzz_target.sh without -seed (tests/fuzz/README.md).
    add_test(NAME fuzz_short_${target}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh ${fuzz_bin_dir}/fuzz_${target}
              ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${CMAKE_CURRENT_BINARY_DIR}/work/${target} ${GBC_FUZZ_SECONDS}
              -seed=1)
    math(EXPR fuzz_timeout "${GBC_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz_short_${target} PROPERTIES TIMEOUT ${fuzz_timeout} LABELS fuzz)
  endforeach()
endif()
