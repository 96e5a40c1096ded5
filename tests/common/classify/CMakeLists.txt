# Tests of common/classify (explicit list).
gbc_add_test(part_code_test SOURCES part_code_test.cpp)
gbc_add_test(handle_classifier_test SOURCES handle_classifier_test.cpp)
gbc_add_test(training_archetypes_test SOURCES training_archetypes_test.cpp)
target_compile_definitions(handle_classifier_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gbc_add_test(part_model_test SOURCES part_model_test.cpp)
gbc_add_test(tournament_summary_test SOURCES tournament_summary_test.cpp)
gbc_add_test(workshop_tool_grasp_test SOURCES workshop_tool_grasp_test.cpp)
target_compile_definitions(workshop_tool_grasp_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Not a ctest: held-out objects through the pipeline under several training seeds.
gbc_add_bench(classifier_bench SOURCES classifier_bench.cpp)
target_compile_definitions(classifier_bench PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
