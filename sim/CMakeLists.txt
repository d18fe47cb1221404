add_executable(sceam-sim
  main.cpp
)
target_link_libraries(sceam-sim PRIVATE sceam::core nlohmann_json::nlohmann_json CLI11::CLI11)
