# gbc's libFuzzer targets: a standalone clang project, configured and built by the main build
# (tests/fuzz/CMakeLists.txt, ExternalProject gbc_fuzz_targets) because the main build is g++.
#
# Instrumented here (clang, -fsanitize=fuzzer-no-link,address,undefined): what a hostile input
# reaches first and where coverage guides the fuzzer: the mesh intake (common/mesh), the generated
# IDL types' CDR code, the services' IDL <-> library conversions and stage request functions, and
# the fuzz entry points. Everything deeper (segmentation, fitting, classification, planning) is
# linked from the main build's g++ libraries: ASan still sees their heap through its allocator
# and any crash in them, without their coverage; compiling it here too would cost minutes of CI.
# An instrumented object defines every symbol of its source file, so the linker never takes the
# g++ copy of that file from the libraries.
#
# Inputs (-D): GBC_SOURCE_DIR, GBC_FUZZ_TARGETS (names, "|"-separated), GBC_IDL_INCLUDE_DIR (the
# main build's generated idl/include), GBC_SERVICES_LIB, GBC_COMMON_LIB, GBC_IDL_LIB,
# GBC_COMMAND_LINE_LIB (the main build's static libraries), GBC_VERSION.
cmake_minimum_required(VERSION 3.22)
project(gbc_fuzz_targets LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# The main build's dependencies (common/ and services/ CMakeLists), found again for linking.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Qhull REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(GBC_OPENCV_INCLUDE_DIR opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core ml imgproc imgcodecs)
  find_library(GBC_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  list(APPEND opencv_libraries ${GBC_OPENCV_${module}_LIBRARY})
endforeach()

set(idl ${GBC_IDL_INCLUDE_DIR}/gbc)
set(src ${GBC_SOURCE_DIR})
add_library(gbc_fuzz_instrumented OBJECT
  # mesh intake
  ${src}/common/mesh/triangle_mesh.cpp
  ${src}/common/mesh/mass_properties.cpp
  ${src}/common/mesh/mesh_topology.cpp
  ${src}/common/mesh/vertex_normals.cpp
  ${src}/common/mesh/clean_mesh.cpp
  ${src}/common/mesh/orient_faces.cpp
  ${src}/common/mesh/length_unit.cpp
  ${src}/common/mesh/mesh_intake_error.cpp
  ${src}/common/mesh/mesh_file_scan.cpp
  ${src}/common/mesh/mesh_report.cpp
  ${src}/common/mesh/read_mesh_file.cpp
  ${src}/common/mesh/intake_mesh.cpp
  ${src}/common/mesh/load_mesh.cpp
  # generated types (their TypeObject files come from the g++ library)
  ${idl}/Common.cxx ${idl}/CommonPubSubTypes.cxx
  ${idl}/MeshRequest.cxx ${idl}/MeshRequestPubSubTypes.cxx
  ${idl}/SegmentedMesh.cxx ${idl}/SegmentedMeshPubSubTypes.cxx
  ${idl}/PartModels.cxx ${idl}/PartModelsPubSubTypes.cxx
  ${idl}/HandleChoice.cxx ${idl}/HandleChoicePubSubTypes.cxx
  ${idl}/GraspResult.cxx ${idl}/GraspResultPubSubTypes.cxx
  ${idl}/ServiceStatus.cxx ${idl}/ServiceStatusPubSubTypes.cxx
  # the services' conversions and stage work
  ${src}/services/dds/mesh_request_convert.cpp
  ${src}/services/dds/segmented_mesh_convert.cpp
  ${src}/services/dds/part_models_convert.cpp
  ${src}/services/dds/grasp_result_convert.cpp
  ${src}/services/segmenter/segment_request.cpp
  ${src}/services/fitter/fit_request.cpp
  ${src}/services/classifier/classify_request.cpp
  ${src}/services/planner/plan_request.cpp
  # the fuzz entry points
  ${src}/tests/fuzz/fuzz_entry_points.cpp
  ${src}/tests/fuzz/fuzz_seed_pipeline.cpp)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
target_compile_options(gbc_fuzz_instrumented PUBLIC -O1 -g -fno-omit-frame-pointer ${sanitizers}
                                             PRIVATE -fsanitize=fuzzer-no-link)
target_include_directories(gbc_fuzz_instrumented PUBLIC ${src}/common ${src}/services ${src}/tests/fuzz)
target_include_directories(gbc_fuzz_instrumented SYSTEM PUBLIC ${GBC_IDL_INCLUDE_DIR} ${GBC_OPENCV_INCLUDE_DIR})
target_compile_definitions(gbc_fuzz_instrumented PUBLIC
  # as gbc_services defines them (services/CMakeLists.txt)
  GBC_DEFAULT_QOS_FILE="${src}/deploy/dds/qos.xml"
  GBC_DEFAULT_HANDLE_MODEL="${src}/common/classify/model/handle_model.yml"
  GBC_VERSION="${GBC_VERSION}"
  GBC_FUZZ_SOURCE_DIR="${src}/tests/fuzz")  # the committed seeds (fixed partners of the planner's join)
target_link_libraries(gbc_fuzz_instrumented PUBLIC Eigen3::Eigen fastrtps fastcdr assimp::assimp yaml-cpp nlohmann_json::nlohmann_json)
# gbc's own rule, for the files of this directory's project (the rest is checked by the g++ build).
set_source_files_properties(${src}/tests/fuzz/fuzz_entry_points.cpp ${src}/tests/fuzz/fuzz_seed_pipeline.cpp
                            PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic;-Werror")

string(REPLACE "|" ";" targets "${GBC_FUZZ_TARGETS}")
foreach(target IN LISTS targets)
  add_executable(fuzz_${target} ${src}/tests/fuzz/fuzz_target_main.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE GBC_FUZZ_TARGET="${target}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Werror)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_libraries(fuzz_${target} PRIVATE gbc_fuzz_instrumented
    -Wl,--start-group ${GBC_SERVICES_LIB} ${GBC_COMMON_LIB} ${GBC_IDL_LIB} ${GBC_COMMAND_LINE_LIB} -Wl,--end-group
    fastrtps fastcdr assimp::assimp yaml-cpp Qhull::qhull_r SQLite::SQLite3 ${opencv_libraries} Threads::Threads)
endforeach()
