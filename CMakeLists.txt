cmake_minimum_required(VERSION 3.25)
project(occusim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OCCUSIM_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(OCCUSIM_BENCH "Define the Google Benchmark program occusim_bench (built by `make bench`, not by `make test`)" ON)
# Precompiled headers (the heavy, stable third-party and standard headers; one per target): parsing
# Eigen, GoogleTest and CLI11 anew took a third to two thirds of each file's compile time (e.g. the
# sanitizer build's dynamics/joint.cpp: 8.4 s CPU without, 5.5 s with). OFF checks that every file
# still includes what it uses.
option(OCCUSIM_PCH "Precompile the heavy third-party headers (Eigen, GoogleTest, CLI11)" ON)
# Unity build: each target's sources are compiled in batches of 8 per translation unit, so that the
# heavy headers (Eigen, GoogleTest, the project's own) are parsed and instantiated once per batch,
# not once per file (the sanitizer build's library: 186 s -> 116 s wall on 2 cores). A name at file
# scope (an anonymous namespace's too) must therefore be unique across the files of a target: shared
# constants are in math/units.hpp, shared test helpers in tests/support/. OFF compiles file by file
# (faster to rebuild one edited file; also checks that no file leans on another's names).
option(OCCUSIM_UNITY "Compile each target's sources in unity batches of 8" ON)
if(OCCUSIM_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# AddressSanitizer + UndefinedBehaviorSanitizer (with float-cast-overflow) for every target (CMakePresets.json `asan-ubsan`,
# `make test-sanitize`). Any undefined behaviour aborts the test that triggers it.
option(OCCUSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer target over the scenario loader (clang only; CMakePresets.json `fuzz`, `make fuzz`).
option(OCCUSIM_FUZZ "Build the libFuzzer target occusim_fuzz_scenario (needs clang)" OFF)
if(OCCUSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OCCUSIM_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  set(OCCUSIM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OCCUSIM_SANITIZE)
  # float-cast-overflow is not part of GCC's `undefined`: a double beyond an integer's range cast to
  # it (a count from a user's number) is undefined behaviour the build must stop on (issue 18, item 8).
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

set(OCCUSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++ for `"literal" + std::string`
  # at -O2/-O3 (GCC bug 105651, fixed in GCC 13). The same inlined libstdc++ code gives false
  # -Wstringop-overflow ("bound between 9223372036854775810 and 18446744073709551615") and
  # -Warray-bounds ("pointer overflow between offset [2, 9223372036854775807]") positives whenever the
  # inliner sees it differently, as it does with the precompiled headers (model/belt.cpp:26, -O3).
  # Real out-of-bounds accesses are the sanitizer build's job (docs/reliability.md).
  list(APPEND OCCUSIM_WARNINGS -Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
endif()
if(OCCUSIM_WERROR)
  list(APPEND OCCUSIM_WARNINGS -Werror)
endif()

# Built-in occupant data files are compiled in, so the binary runs from anywhere.
file(GLOB OCCUSIM_OCCUPANT_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/occupants/*.yaml)
set(OCCUSIM_EMBED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_occupants.cpp)
add_custom_command(
  OUTPUT ${OCCUSIM_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OCCUSIM_EMBED_CPP} "-DFILES=${OCCUSIM_OCCUPANT_FILES}"
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${OCCUSIM_OCCUPANT_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding built-in occupant data")
file(GLOB OCCUSIM_SEAT_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/seats/*.yaml)
set(OCCUSIM_EMBED_SEATS_CPP ${CMAKE_BINARY_DIR}/generated/embedded_seats.cpp)
add_custom_command(
  OUTPUT ${OCCUSIM_EMBED_SEATS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OCCUSIM_EMBED_SEATS_CPP} "-DFILES=${OCCUSIM_SEAT_FILES}" -DFUNC=embedded_seats
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${OCCUSIM_SEAT_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding built-in seat data")

# The front end of report.html (web/, docs/report.md): npm packages pinned by web/package-lock.json
# (`npm ci`, rerun only when the lock file changes), bundled by esbuild (web/build.mjs) into one JS
# and one CSS text that are compiled into the binary, so `occusim` writes a self-contained report
# from anywhere, with no network at run or view time. The report is a required part: no npm, no build.
find_program(OCCUSIM_NODE node)
find_program(OCCUSIM_NPM npm)
if(NOT OCCUSIM_NODE OR NOT OCCUSIM_NPM)
  message(FATAL_ERROR "occusim: node and npm are needed to build the HTML report's front end (web/); "
                      "run scripts/setup.sh (it installs Debian's nodejs and npm) or install Node.js >= 18 and npm")
endif()
set(OCCUSIM_WEB_DIR ${CMAKE_SOURCE_DIR}/web)
set(OCCUSIM_NPM_STAMP ${OCCUSIM_WEB_DIR}/node_modules/.occusim-npm-ci.stamp)  # gone with node_modules
add_custom_command(
  OUTPUT ${OCCUSIM_NPM_STAMP}
  COMMAND ${OCCUSIM_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${OCCUSIM_NPM_STAMP}
  WORKING_DIRECTORY ${OCCUSIM_WEB_DIR}
  DEPENDS ${OCCUSIM_WEB_DIR}/package.json ${OCCUSIM_WEB_DIR}/package-lock.json
  COMMENT "npm ci in web/ (the report's front-end packages)")
file(GLOB OCCUSIM_WEB_SOURCES CONFIGURE_DEPENDS ${OCCUSIM_WEB_DIR}/src/*)
set(OCCUSIM_BUNDLE_CPP ${CMAKE_BINARY_DIR}/generated/report_bundle.cpp)
add_custom_command(
  OUTPUT ${OCCUSIM_BUNDLE_CPP}
  COMMAND ${OCCUSIM_NODE} ${OCCUSIM_WEB_DIR}/build.mjs ${OCCUSIM_BUNDLE_CPP}
  DEPENDS ${OCCUSIM_NPM_STAMP} ${OCCUSIM_WEB_SOURCES} ${OCCUSIM_WEB_DIR}/build.mjs
  COMMENT "Bundling the report's front end (web/src) with esbuild")

file(GLOB_RECURSE OCCUSIM_SOURCES CONFIGURE_DEPENDS src/occusim/*.cpp)
add_library(occusim_core STATIC ${OCCUSIM_SOURCES} ${OCCUSIM_EMBED_CPP} ${OCCUSIM_EMBED_SEATS_CPP} ${OCCUSIM_BUNDLE_CPP})
target_include_directories(occusim_core PUBLIC src)
target_compile_options(occusim_core PRIVATE ${OCCUSIM_WARNINGS})
target_compile_definitions(occusim_core PUBLIC OCCUSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(occusim_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)

file(GLOB OCCUSIM_APP_SOURCES CONFIGURE_DEPENDS apps/occusim/*.cpp)
add_executable(occusim ${OCCUSIM_APP_SOURCES})
target_compile_options(occusim PRIVATE ${OCCUSIM_WARNINGS})
target_link_libraries(occusim PRIVATE occusim_core CLI11::CLI11)

if(OCCUSIM_FUZZ)
  add_executable(occusim_fuzz_scenario fuzz/scenario_fuzz.cpp)
  target_link_libraries(occusim_fuzz_scenario PRIVATE occusim_core)
  target_link_options(occusim_fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(occusim_fuzz_scenario PRIVATE
    OCCUSIM_FUZZ_CSV_DIR="${CMAKE_SOURCE_DIR}/tests/data/scenarios")
  # What `occusim plot` and `occusim report` read back: plots.json, summary.json, the gnuplot script.
  add_executable(occusim_fuzz_run_files fuzz/run_files_fuzz.cpp)
  target_link_libraries(occusim_fuzz_run_files PRIVATE occusim_core)
  target_link_options(occusim_fuzz_run_files PRIVATE -fsanitize=fuzzer)
  # What `occusim run` does after loading, in memory: settle, run, sample every channel, injury.
  add_executable(occusim_fuzz_run fuzz/run_fuzz.cpp)
  target_link_libraries(occusim_fuzz_run PRIVATE occusim_core)
  target_link_options(occusim_fuzz_run PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(occusim_fuzz_run PRIVATE
    OCCUSIM_FUZZ_CSV_DIR="${CMAKE_SOURCE_DIR}/tests/data/scenarios")
endif()

enable_testing()
# Every test, the sanitizer build's too (issue 18, item 8: the whole suite clean under ASan + UBSan;
# with the unity build and the PCH its validation tests cost about 80 s more than the unit tests).
file(GLOB OCCUSIM_TEST_SOURCES CONFIGURE_DEPENDS tests/unit/*.cpp tests/validation/*.cpp)
add_executable(occusim_tests ${OCCUSIM_TEST_SOURCES})
# It replaces malloc/calloc/realloc: compiled on its own, beside no other code.
set_source_files_properties(tests/unit/alloc_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_options(occusim_tests PRIVATE ${OCCUSIM_WARNINGS})
# The test code itself at -O1 in Release: it is 46 % of the build's compile time and gains nothing
# from -O3 (scenario_test.cpp 16.2 -> 11.7 s CPU); the library under test keeps the Release flags.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(occusim_tests PRIVATE -O1)
endif()
target_compile_definitions(occusim_tests PRIVATE
  OCCUSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OCCUSIM_CLI="$<TARGET_FILE:occusim>")
if(OCCUSIM_SANITIZE)
  # ASan owns malloc: the test-only malloc interposition (tests/unit/alloc_counter.cpp) is left out
  # and the allocation-counting tests skip themselves.
  target_compile_definitions(occusim_tests PRIVATE OCCUSIM_NO_ALLOC_COUNTER)
endif()
target_link_libraries(occusim_tests PRIVATE occusim_core GTest::gtest GTest::gtest_main)
add_dependencies(occusim_tests occusim)
include(GoogleTest)
gtest_discover_tests(occusim_tests DISCOVERY_TIMEOUT 60)

# Browser tests of report.html: Node drives Debian's headless Chromium through playwright-core
# (web/test/, docs/report.md). Output (reports, screenshots) under build/test-output/report.
find_program(OCCUSIM_CHROMIUM NAMES chromium chromium-browser PATHS /usr/bin)
if(NOT OCCUSIM_SANITIZE)  # the browser test checks the page, not memory safety
add_test(NAME report.browser
         COMMAND ${OCCUSIM_NODE} --test --test-reporter=spec ${OCCUSIM_WEB_DIR}/test/report_browser.test.mjs)
set_tests_properties(report.browser PROPERTIES TIMEOUT 180 ENVIRONMENT
  "OCCUSIM_CLI=$<TARGET_FILE:occusim>;OCCUSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};OCCUSIM_CHROMIUM=${OCCUSIM_CHROMIUM};OCCUSIM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/report")
endif()

# Precompiled headers: only third-party and standard headers, which do not change with the project's
# sources, so editing a project header never rebuilds a PCH. Each target gets its own (GCC needs the
# PCH built with the target's flags). Nothing here may change what the code means: every header in a
# list is already included by most of the target's files.
if(OCCUSIM_PCH)
  set(OCCUSIM_PCH_STD <algorithm> <array> <cmath> <cstddef> <filesystem> <fstream> <limits> <map>
      <memory> <numbers> <optional> <sstream> <stdexcept> <string> <string_view> <vector>)
  set(OCCUSIM_PCH_EIGEN <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky>)
  target_precompile_headers(occusim_core PRIVATE ${OCCUSIM_PCH_STD} ${OCCUSIM_PCH_EIGEN})
  # The generated files are only byte arrays.
  set_source_files_properties(${OCCUSIM_EMBED_CPP} ${OCCUSIM_EMBED_SEATS_CPP} ${OCCUSIM_BUNDLE_CPP}
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  target_precompile_headers(occusim PRIVATE ${OCCUSIM_PCH_STD} ${OCCUSIM_PCH_EIGEN} <iostream> <CLI/CLI.hpp>
                            <nlohmann/json.hpp>)
  target_precompile_headers(occusim_tests PRIVATE ${OCCUSIM_PCH_STD} ${OCCUSIM_PCH_EIGEN} <random>
                            <gtest/gtest.h>)
  # It defines malloc/calloc/realloc, which <cstdlib> (pulled in by the PCH) declares noexcept.
  set_source_files_properties(tests/unit/alloc_counter.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()

if(OCCUSIM_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB OCCUSIM_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  # Not part of `all`: `make test` does not run it, `make bench` builds it (--target occusim_bench).
  add_executable(occusim_bench EXCLUDE_FROM_ALL ${OCCUSIM_BENCH_SOURCES})
  target_link_libraries(occusim_bench PRIVATE occusim_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(occusim_bench PRIVATE OCCUSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
