# Tests of common/pipeline (explicit list).
gbc_add_test(plan_object_test SOURCES plan_object_test.cpp)
target_compile_definitions(plan_object_test PRIVATE GBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gbc_add_test(plan_on_handle_test SOURCES plan_on_handle_test.cpp)
