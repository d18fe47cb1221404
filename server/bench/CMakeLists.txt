# A loopback load client for sceamd (built, never timed by the tests):
#   build-server/bin/sceamd --port 8080 --data-dir /tmp/bench &
#   build-server/bin/sceamd-load --url http://127.0.0.1:8080
add_executable(sceamd-load scan_load_client.cpp)
target_link_libraries(sceamd-load PRIVATE httplib::httplib nlohmann_json::nlohmann_json CLI11::CLI11)
