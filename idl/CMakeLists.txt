# gbc message types: C++ generated at build time by fastddsgen from the IDL files here.
#
#   target gbc_idl        the product types (static, PIC); include as "gbc/MeshRequest.h",
#                         "gbc/MeshRequestPubSubTypes.h", ... (one trio per IDL file)
#   target gbc_idl_bench  bench-only types (idl/bench/), never linked by the product
#
# Generated code is compiled without gbc_warnings and its include directory is SYSTEM, so its
# warnings neither fail a -Werror build nor leak into consumers.

find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

# gbc_generate_idl(<out_var> <output_dir> <idl files...>)
# Runs fastddsgen once over all files (they include one another) and sets <out_var> to the
# list of generated sources and headers, named explicitly (no GLOB).
function(gbc_generate_idl out_var output_dir)
  set(idl_files ${ARGN})
  set(outputs "")
  foreach(idl IN LISTS idl_files)
    get_filename_component(stem "${idl}" NAME_WE)
    foreach(suffix "" PubSubTypes TypeObject)
      list(APPEND outputs "${output_dir}/${stem}${suffix}.h" "${output_dir}/${stem}${suffix}.cxx")
    endforeach()
  endforeach()
  # The generated sources, "|"-separated, for the length guard (guard_sequence_lengths.cmake).
  set(sources ${outputs})
  list(FILTER sources INCLUDE REGEX "\\.cxx$")
  string(REPLACE ";" "|" sources "${sources}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${output_dir}"
    COMMAND "${FASTDDSGEN_EXECUTABLE}" -typeobject -replace
            -I "${CMAKE_CURRENT_SOURCE_DIR}" -d "${output_dir}" ${idl_files}
    COMMAND ${CMAKE_COMMAND} "-DGBC_GENERATED_SOURCES=${sources}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/guard_sequence_lengths.cmake"
    DEPENDS ${idl_files} "${CMAKE_CURRENT_SOURCE_DIR}/guard_sequence_lengths.cmake"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    COMMENT "fastddsgen: generating ${output_dir}"
    VERBATIM)
  set(${out_var} ${outputs} PARENT_SCOPE)
endfunction()

# gbc_idl_library(<target> <outputs...>): a static PIC library of generated code.
function(gbc_idl_library target include_dir)
  set(sources ${ARGN})
  add_library(${target} STATIC ${sources})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} SYSTEM PUBLIC "${include_dir}")
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
endfunction()

set(GBC_IDL_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/Common.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/MeshRequest.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/SegmentedMesh.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/PartModels.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/HandleChoice.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/GraspResult.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/ServiceStatus.idl)
set(GBC_IDL_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
gbc_generate_idl(gbc_idl_generated ${GBC_IDL_INCLUDE_DIR}/gbc ${GBC_IDL_FILES})
gbc_idl_library(gbc_idl ${GBC_IDL_INCLUDE_DIR} ${gbc_idl_generated})

if(GBC_BUILD_TESTS)
  set(GBC_IDL_BENCH_FILES ${CMAKE_CURRENT_SOURCE_DIR}/bench/BenchMesh.idl)
  set(GBC_IDL_BENCH_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include_bench)
  gbc_generate_idl(gbc_idl_bench_generated ${GBC_IDL_BENCH_INCLUDE_DIR}/gbc_bench ${GBC_IDL_BENCH_FILES})
  gbc_idl_library(gbc_idl_bench ${GBC_IDL_BENCH_INCLUDE_DIR} ${gbc_idl_bench_generated})
endif()
