find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer keeps link time low on two cores.
add_executable(core_tests
  core/io/grey_image_test.cpp
  core/io/map_yaml_test.cpp
  core/io/raster_floor_plan_test.cpp
  core/depth/boundary_distance_test.cpp
  core/exploration/viewpoint_detector_test.cpp
  core/exploration/frontier_strategy_test.cpp
  core/exploration/goal_sequencer_test.cpp
  core/exploration/isceam_strategy_test.cpp
  core/exploration/sceam_strategy_test.cpp
  core/exploration/strategy_factory_test.cpp
  core/frontier/wavefront_frontier_detector_test.cpp
  core/planning/grid_search_test.cpp
  core/planning/planning_grid_raster_test.cpp
  core/planning/traversability_grid_test.cpp
  core/tsp/ant_colony_test.cpp
  core/tsp/held_karp_test.cpp
  core/tsp/open_path_solver_test.cpp
  core/geometry/polygon_containment_test.cpp
  core/io/floor_plan_json_test.cpp
  core/gp/gaussian_process_test.cpp
  core/peaks/peak_local_max_test.cpp
  core/peaks/prominence_peaks_test.cpp
  core/polygon/douglas_peucker_test.cpp
  core/polygon/polygon_ops_test.cpp
  core/polygon/polygon_preparation_test.cpp
  core/render/bar_chart_test.cpp
  core/render/bitmap_font_test.cpp
  core/render/colormap_test.cpp
  core/render/map_view_test.cpp
  core/render/mesh_view_test.cpp
  core/grid/occupancy_grid_synthetic_test.cpp
  core/grid/occupancy_grid_test.cpp
  core/grid/ray_casting_test.cpp
  core/io/carmen_log_test.cpp
  core/mapping/carmen_replay_test.cpp
  core/mapping/mapper_test.cpp
  core/mapping/odometry_drift_test.cpp
  core/mapping/polygon_map_test.cpp
  core/mapping/trajectory_test.cpp
  core/scan/scan_validation_test.cpp
  core/scan_matching/icp_scan_matcher_test.cpp
  core/scan_matching/point_map_test.cpp
  core/scan_matching/scan_matcher_test.cpp
  core/simulation/differential_drive_test.cpp
  core/simulation/exploration_run_test.cpp
  core/simulation/explorable_space_test.cpp
  core/simulation/house_generator_test.cpp
  core/simulation/map_coverage_test.cpp
  core/simulation/navigator_test.cpp
  core/simulation/oracle_tour_test.cpp
  core/simulation/path_repetition_test.cpp
  core/simulation/room_map_test.cpp
  core/simulation/simulated_lidar_test.cpp
  core/simulation/wall_index_test.cpp
)
target_link_libraries(core_tests PRIVATE sceam::core GTest::gtest_main PNG::PNG nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The whole tree must be formatted by the root .clang-format.
add_test(NAME format_check COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format.sh)

# Room ground truth: complete-map viewpoints of our defaults on the 13 plans with rooms
# in ../shared (Debian's python3, which has numpy, scipy and PIL).
add_test(NAME room_hit
         COMMAND /usr/bin/python3 ${SCEAM_SHARED_DIR}/tools/room_hit.py --bin ${CMAKE_BINARY_DIR}/bin
                 --min-hit 0.95 --max-extra 0.15)

add_test(NAME viewpoints_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/viewpoints_cli_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${SCEAM_SHARED_DIR} ${CMAKE_SOURCE_DIR}/examples/plans)

# The simulator's experiment machinery (sim/), apart from its command line.
add_executable(sim_tests
  sim/bench_charts_test.cpp
  sim/bench_summary_test.cpp
  sim/experiment_test.cpp
  sim/house_json_test.cpp
  sim/plan_files_test.cpp
  sim/session_settings_test.cpp
)
target_link_libraries(sim_tests PRIVATE sceam_sim_experiments GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

# API tests: the real sceamd on 127.0.0.1 with an ephemeral port and a temporary data dir,
# every response checked against api/openapi.yaml (Debian's python3: jsonschema, yaml).
foreach(api_test sessions floorplans scans concurrency durability limits_and_auth plans events
                 export_import simulator_over_rest bad_input security disk_full)
  add_test(NAME api_${api_test}
           COMMAND /usr/bin/python3 -B run_api_tests.py test_${api_test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/api)
  set_tests_properties(api_${api_test} PROPERTIES TIMEOUT 900 ENVIRONMENT
    "SCEAMD=$<TARGET_FILE:sceamd>;SCEAM_SIM=$<TARGET_FILE:sceam-sim>;SCEAM_OPENAPI=${CMAKE_SOURCE_DIR}/api/openapi.yaml;SCEAM_SHARED_DIR=${SCEAM_SHARED_DIR}")
endforeach()

# Dockerfile, docker-compose.yml and scripts/demo.sh without a Docker engine: every path,
# port, user and flag they name exists and the binaries accept it.
add_test(NAME deployment_files
         COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/deploy/check_deployment.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
# Renders: the real sceamd's PNGs decoded with PIL (python3-pil).
add_test(NAME api_renders
         COMMAND /usr/bin/python3 -B run_api_tests.py test_renders
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/api)
set_tests_properties(api_renders PROPERTIES TIMEOUT 900 ENVIRONMENT
  "SCEAMD=$<TARGET_FILE:sceamd>;SCEAM_OPENAPI=${CMAKE_SOURCE_DIR}/api/openapi.yaml;SCEAM_SHARED_DIR=${SCEAM_SHARED_DIR}")
# The page in web_static/ in headless Chromium against a live sceamd; screenshots are left
# in the build tree's web-test/.
add_test(NAME web_page
         COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/web/page_test.py
                 ${CMAKE_BINARY_DIR}/web-test)
set_tests_properties(web_page PROPERTIES TIMEOUT 900 ENVIRONMENT
  "SCEAMD=$<TARGET_FILE:sceamd>;SCEAM_OPENAPI=${CMAKE_SOURCE_DIR}/api/openapi.yaml;SCEAM_SHARED_DIR=${SCEAM_SHARED_DIR}")
add_test(NAME simulator_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulator_cli_test.sh ${CMAKE_BINARY_DIR}/bin)
