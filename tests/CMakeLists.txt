find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer keeps link time low on two cores.
add_executable(core_tests
  core/polygon/douglas_peucker_test.cpp
)
target_link_libraries(core_tests PRIVATE sceam::core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
