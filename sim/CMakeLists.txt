add_executable(sceam-sim
  main.cpp
  viewpoints_command.cpp
  replay_command.cpp
  run_command.cpp
  run_renders.cpp
  bench_command.cpp
  make_house_command.cpp
  sim_arguments.cpp
)
target_link_libraries(sceam-sim PRIVATE sceam::core nlohmann_json::nlohmann_json CLI11::CLI11)

# The experiment machinery of run and bench and the plan files it reads (no command line),
# linked by sceam-sim and by tests/sim.
add_library(sceam_sim_experiments STATIC
  bench_charts.cpp
  bench_runner.cpp
  bench_summary.cpp
  experiment.cpp
  experiment_inputs.cpp
  house_json.cpp
  http_exploration_service.cpp
  metrics_json.cpp
  plan_files.cpp
  progress_bar.cpp
  run_outputs.cpp
  session_settings.cpp
  timed_exploration_service.cpp
)
target_include_directories(sceam_sim_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The REST client shares the daemon's codecs, so both ends agree on every value's form.
target_link_libraries(sceam_sim_experiments PUBLIC sceam::core sceam::server nlohmann_json::nlohmann_json)
target_link_libraries(sceam-sim PRIVATE sceam_sim_experiments)
