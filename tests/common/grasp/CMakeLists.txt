# Tests and benchmark of common/grasp (explicit lists).
# The exact LP reference (GLPK) lives here, outside gbc_common: benchmarks and tests only.
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)

gbc_add_test(grasp_mechanics_test SOURCES grasp_mechanics_test.cpp)
gbc_add_test(wrench_determinants_test SOURCES wrench_determinants_test.cpp)
gbc_add_test(three_finger_volumes_test SOURCES three_finger_volumes_test.cpp)
gbc_add_test(positive_dependency_test SOURCES positive_dependency_test.cpp)
gbc_add_test(force_cone_test SOURCES force_cone_test.cpp)
gbc_add_test(force_closure_certificate_test SOURCES force_closure_certificate_test.cpp)
gbc_add_test(grasp_planner_test SOURCES grasp_planner_test.cpp)
gbc_add_test(hand_model_test SOURCES hand_model_test.cpp)
target_compile_definitions(hand_model_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_library(gbc_grasp_lp STATIC lp_force_closure.cpp)
  target_include_directories(gbc_grasp_lp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLPK_INCLUDE_DIR})
  target_link_libraries(gbc_grasp_lp PUBLIC gbc_common ${GLPK_LIBRARY} PRIVATE gbc_warnings)
  gbc_add_test(force_closure_test SOURCES force_closure_test.cpp LIBS gbc_grasp_lp)
  gbc_add_bench(bench_fc SOURCES fc_bench.cpp LIBS gbc_grasp_lp)
  target_compile_definitions(bench_fc PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # committed handle model, ../shared tools
else()
  message(STATUS "GLPK not found: force_closure_test and bench_fc are not built (apt-get install libglpk-dev)")
endif()
