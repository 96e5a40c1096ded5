# Deployment tests (issue 8, "Several hosts"): several hosts on one machine as network namespaces
# (virtual_network.h) running the services with the profiles and scripts of deploy/. DDS domain 71
# (tests/CMakeLists.txt). Needs root for `ip netns`; skipped with the reason otherwise. Labels
# "deploy" and "multihost"; the stream test counts as 2 processors for ctest -j.
find_package(nlohmann_json 3 REQUIRED)

gbc_add_test(multihost_test SOURCES multihost_test.cpp virtual_network.cpp
             LIBS gbc_services nlohmann_json::nlohmann_json DDS_DOMAIN 71)
target_include_directories(multihost_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/services/pipeline)
target_compile_definitions(multihost_test PRIVATE
  GBC_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  GBC_CLI_PATH="$<TARGET_FILE:gbc>"
  GBC_SEGMENTER_PATH="$<TARGET_FILE:gbc-segmenter>"
  GBC_FITTER_PATH="$<TARGET_FILE:gbc-fitter>"
  GBC_CLASSIFIER_PATH="$<TARGET_FILE:gbc-classifier>"
  GBC_PLANNER_PATH="$<TARGET_FILE:gbc-planner>")
add_dependencies(multihost_test gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)

set(_deploy_properties_file "${CMAKE_CURRENT_BINARY_DIR}/deploy_test_properties.cmake")
file(WRITE "${_deploy_properties_file}" [=[
foreach(_t IN LISTS multihost_test_TESTS)
  if(_t MATCHES "LosingAFitterHost")
    set_tests_properties("${_t}" PROPERTIES LABELS "deploy;multihost" TIMEOUT 240 PROCESSORS 2)
  else()
    set_tests_properties("${_t}" PROPERTIES LABELS "deploy;multihost" TIMEOUT 180)
  endif()
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_deploy_properties_file}")

# deploy/systemd/install.sh into a staging root: installed programs find share/dds/qos.xml and
# share/model/handle_model.yml by themselves (no DDS participant is created).
gbc_add_test(install_test SOURCES install_test.cpp)
target_compile_definitions(install_test PRIVATE
  GBC_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  GBC_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(install_test gbc gbc-segmenter gbc-fitter gbc-classifier gbc-planner)
