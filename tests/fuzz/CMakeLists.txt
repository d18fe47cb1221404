# libFuzzer targets, one per decoder of outside input (configured with -DSCEAM_FUZZ=ON and
# clang). Their kept corpus is corpus/<target>/; scripts/fuzz.sh builds and runs them.
set(SCEAM_FUZZ_TARGETS fuzz_scan_json fuzz_session_config fuzz_floor_plan_json
                       fuzz_floor_plan_multipart fuzz_raster_image fuzz_map_yaml fuzz_carmen_log
                       fuzz_session_import)
foreach(target ${SCEAM_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sceam::server)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${SCEAM_FUZZ_TARGETS})
