# services/: everything that sees the generated IDL types.
#   gbc_command_line   the flag parser of gbc and the services (no DDS)
#   gbc_services       dds/ (participant, QoS, IDL <-> library conversion, the runtime every stage
#                      shares: sharding, heartbeat, error results) and each stage's work on one
#                      request (segmenter/segment_request, ...), for the services, gbc and tests
#   gbc-segmenter, gbc-fitter, gbc-classifier, gbc-planner   the stage processes
#   gbc                the command-line front end (cli/)
add_library(gbc_command_line STATIC cli/command_line.cpp)
target_include_directories(gbc_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(gbc_command_line PRIVATE gbc_warnings)

add_library(gbc_services STATIC
  dds/topics.cpp
  dds/endpoint_qos.cpp
  dds/participant.cpp
  dds/participant_security.cpp
  dds/handshake_watch.cpp
  dds/installed_file.cpp
  dds/rendezvous.cpp
  dds/stage_runtime.cpp
  dds/service_main.cpp
  dds/stop_signal.cpp
  dds/mesh_request_convert.cpp
  dds/segmented_mesh_convert.cpp
  dds/part_models_convert.cpp
  dds/grasp_result_convert.cpp
  dds/recording.cpp
  dds/request_journal.cpp
  segmenter/segment_request.cpp
  fitter/fit_request.cpp
  classifier/classify_request.cpp
  planner/plan_request.cpp
)
target_include_directories(gbc_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gbc_services PUBLIC gbc_common gbc_idl gbc_command_line fastrtps fastcdr Threads::Threads
                                   PRIVATE gbc_warnings)
find_package(SQLite3 REQUIRED)  # dds/recording.cpp (gbc record / replay), dds/request_journal.cpp (--state-dir)
target_link_libraries(gbc_services PRIVATE SQLite::SQLite3)
# dds/participant_security.cpp (--secure): checks certificates and signed documents before Fast DDS does
find_package(OpenSSL REQUIRED)
find_package(tinyxml2 REQUIRED)
target_link_libraries(gbc_services PRIVATE OpenSSL::Crypto tinyxml2::tinyxml2)
set(GBC_DEFAULT_QOS_FILE "${PROJECT_SOURCE_DIR}/deploy/dds/qos.xml")
set(GBC_DEFAULT_HANDLE_MODEL "${PROJECT_SOURCE_DIR}/common/classify/model/handle_model.yml")
target_compile_definitions(gbc_services PUBLIC
  GBC_DEFAULT_QOS_FILE="${GBC_DEFAULT_QOS_FILE}"
  GBC_DEFAULT_HANDLE_MODEL="${GBC_DEFAULT_HANDLE_MODEL}"
  GBC_VERSION="${PROJECT_VERSION}")

foreach(stage segmenter fitter classifier planner)
  add_executable(gbc-${stage} ${stage}/${stage}_main.cpp)
  target_link_libraries(gbc-${stage} PRIVATE gbc_services gbc_warnings)
endforeach()

add_subdirectory(cli)
