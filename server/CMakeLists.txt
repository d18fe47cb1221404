# The service layer: sceam_server (routes, JSON codec, sessions, journal, metrics) and the
# sceamd executable. httplib, SQLite and spdlog stay in this directory.

set(SCEAM_OPENAPI "${CMAKE_SOURCE_DIR}/api/openapi.yaml")
set(SCEAM_OPENAPI_CPP "${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp")
add_custom_command(
  OUTPUT "${SCEAM_OPENAPI_CPP}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${SCEAM_OPENAPI} -DOUTPUT=${SCEAM_OPENAPI_CPP}
          -DFUNCTION=OpenApiDocument -DNAMESPACE=sceam::server
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_file.cmake"
  DEPENDS "${SCEAM_OPENAPI}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_file.cmake"
  COMMENT "Embedding api/openapi.yaml")

add_library(sceam_server
  src/api_error.cpp
  src/base64.cpp
  src/bearer_auth.cpp
  src/daemon.cpp
  src/decision_routes.cpp
  src/event_streams.cpp
  src/event_log.cpp
  src/floor_plan_decoder.cpp
  src/geometry_codec.cpp
  src/image_encoding.cpp
  src/json_reader.cpp
  src/map_routes.cpp
  src/mesh_codec.cpp
  src/metrics.cpp
  src/option_visitors.cpp
  src/render_cache.cpp
  src/render_routes.cpp
  src/plan_codec.cpp
  src/request_context.cpp
  src/response_codec.cpp
  src/route_table.cpp
  src/scan_codec.cpp
  src/session.cpp
  src/session_config.cpp
  src/session_decisions.cpp
  src/session_events.cpp
  src/session_journal.cpp
  src/session_queries.cpp
  src/session_routes.cpp
  src/session_store.cpp
  src/sqlite_connection.cpp
  src/system_routes.cpp
  src/transfer_routes.cpp
  src/session_transfer.cpp
  src/viewpoint_cache.cpp
  "${SCEAM_OPENAPI_CPP}"
)
add_library(sceam::server ALIAS sceam_server)
target_include_directories(sceam_server PUBLIC include)
target_link_libraries(sceam_server
  PUBLIC sceam::core nlohmann_json::nlohmann_json httplib::httplib spdlog::spdlog
  PRIVATE SQLite::SQLite3 PNG::PNG ZLIB::ZLIB)

add_executable(sceamd sceamd/main.cpp)
target_link_libraries(sceamd PRIVATE sceam::server CLI11::CLI11)
target_compile_definitions(sceamd PRIVATE SCEAM_WEB_STATIC_DIR="${CMAKE_SOURCE_DIR}/web_static")

add_subdirectory(bench)
