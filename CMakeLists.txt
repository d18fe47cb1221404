cmake_minimum_required(VERSION 3.25)
project(sceam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One instruction set for every machine of the class, so that results and benchmarks
# are comparable across machines; never -march=native.
set(SCEAM_ARCH_FLAGS -march=x86-64-v3 -ffp-contract=off CACHE STRING "Target ISA flags")
add_compile_options(${SCEAM_ARCH_FLAGS})
add_compile_options(-Wall -Wextra -Wpedantic -Werror=return-type -Werror=switch
                    -Werror=uninitialized)

option(SCEAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SCEAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets of every decoder (tests/fuzz; clang only): the libraries get coverage
# instrumentation and the sanitizers, the targets libFuzzer's main.
option(SCEAM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(SCEAM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The binaries find libsceam_icp.so as $ORIGIN/../lib, in the build tree and wherever bin/
# and lib/ are copied side by side (the Docker image's /usr/local).
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

# Where the shared test data lives (../shared beside the checkout, in CI too).
set(SCEAM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared data and anchors")

# Before any find_package: some package configs leave BUILD_TESTING set to OFF.
include(CTest)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(CGAL REQUIRED)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
# Debian's libcpp-httplib-dev (0.11, a compiled library) ships only a pkg-config file.
find_package(httplib CONFIG QUIET)
if(NOT httplib_FOUND)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
  add_library(httplib::httplib ALIAS PkgConfig::HTTPLIB)
endif()

add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(sim)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SCEAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# The Google Benchmark programs; the sanitizer build leaves them out (timings under ASan
# mean nothing, and they cost minutes of its build).
option(SCEAM_BENCHMARKS "Build the benchmarks in bench/" ON)
if(SCEAM_BENCHMARKS)
  add_subdirectory(bench)
endif()
