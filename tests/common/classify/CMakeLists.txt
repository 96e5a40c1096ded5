# Tests of common/classify (explicit list).
gbc_add_test(part_code_test SOURCES part_code_test.cpp)
gbc_add_test(handle_classifier_test SOURCES handle_classifier_test.cpp)
gbc_add_test(training_archetypes_test SOURCES training_archetypes_test.cpp)
target_compile_definitions(handle_classifier_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gbc_add_test(part_model_test SOURCES part_model_test.cpp)
