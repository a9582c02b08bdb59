cmake_minimum_required(VERSION 3.25)
project(erythro VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ERYTHRO_SANITIZE "Build with address + undefined-behaviour sanitizers" OFF)
option(ERYTHRO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ERYTHRO_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
# libFuzzer targets (fuzz/): needs clang (the `fuzz` preset: clang-14, libclang-rt-14-dev).
option(ERYTHRO_FUZZ "Build the libFuzzer targets, everything instrumented for fuzzing + ASan + UBSan" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Ceres REQUIRED)
# OpenMP (g++'s libgomp; optional: clang without libomp builds serial) threads the energy terms'
# element loops (include/erythro/energy/element_schedule.hpp), deterministically.
find_package(OpenMP COMPONENTS CXX)
# MPI is optional: without it `erythro sweep` runs locally only.
find_package(MPI COMPONENTS CXX)
# librsvg (+ cairo): the PNG copy of every SVG plot.
find_package(PkgConfig REQUIRED)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): Newton's sparse Cholesky factorisation.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)

set(ERYTHRO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)

add_library(erythro_options INTERFACE)
target_compile_options(erythro_options INTERFACE ${ERYTHRO_WARNINGS})
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(erythro_options INTERFACE -O3)
endif()
if(ERYTHRO_SANITIZE)
  target_compile_options(erythro_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(erythro_options INTERFACE -fsanitize=address,undefined)
endif()
if(ERYTHRO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ERYTHRO_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  # Coverage instrumentation for libFuzzer in every erythro object; the fuzz targets alone link
  # the fuzzer's main (fuzz/CMakeLists.txt).
  target_compile_options(erythro_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(erythro_options INTERFACE -fsanitize=address,undefined)
endif()

# The preset data file is compiled into the library so the binary works from any directory.
file(READ ${CMAKE_SOURCE_DIR}/data/presets.toml ERYTHRO_PRESETS_TOML)
configure_file(${CMAKE_SOURCE_DIR}/src/config/embedded_presets.cpp.in
               ${CMAKE_BINARY_DIR}/generated/embedded_presets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/presets.toml)

file(GLOB_RECURSE ERYTHRO_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(erythro_lib STATIC ${ERYTHRO_LIB_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_presets.cpp)
target_include_directories(erythro_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(erythro_lib PUBLIC ERYTHRO_VERSION="${PROJECT_VERSION}")
target_link_libraries(erythro_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus SQLite::SQLite3 Ceres::ceres PkgConfig::RSVG erythro_options)
# GLib's and librsvg's headers are not -Wpedantic clean; system headers.
target_include_directories(erythro_lib SYSTEM PRIVATE ${RSVG_INCLUDE_DIRS} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(erythro_lib PRIVATE ${CHOLMOD_LIBRARY})
# Eigen's own OpenMP (dense products) stays off: erythro's threading is its deterministic element
# loops alone.
target_compile_definitions(erythro_lib PUBLIC EIGEN_DONT_PARALLELIZE)
if(OpenMP_CXX_FOUND)
  target_link_libraries(erythro_lib PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(erythro_lib PUBLIC ERYTHRO_HAVE_OPENMP=1)
endif()

# The report's script (web/dist, built from web/src by `npm run build`, committed) and style are
# assembled into the library, so every report.html is self-contained and the binary needs no
# files at run time (src/report/report_assets.cpp, .incbin).
set(ERYTHRO_REPORT_JS ${CMAKE_SOURCE_DIR}/web/dist/erythro-report.js)
set(ERYTHRO_REPORT_CSS ${CMAKE_SOURCE_DIR}/web/src/report.css)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/report/report_assets.cpp PROPERTIES
  OBJECT_DEPENDS "${ERYTHRO_REPORT_JS};${ERYTHRO_REPORT_CSS}"
  COMPILE_DEFINITIONS "ERYTHRO_REPORT_JS_PATH=\"${ERYTHRO_REPORT_JS}\";ERYTHRO_REPORT_CSS_PATH=\"${ERYTHRO_REPORT_CSS}\"")
if(MPI_CXX_FOUND)
  target_link_libraries(erythro_lib PRIVATE MPI::MPI_CXX)
  target_compile_definitions(erythro_lib PRIVATE ERYTHRO_HAVE_MPI=1)
endif()
# Eigen's headers are not -Wconversion clean; treat them as system headers.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(erythro_lib SYSTEM PUBLIC ${_eigen_inc})

# The commands (everything in apps/ but main.cpp) as a library, so the tests can check them
# against the scenario registry (tests/cli/scenario_commands_test.cpp).
file(GLOB ERYTHRO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM ERYTHRO_CLI_SOURCES ${CMAKE_SOURCE_DIR}/apps/main.cpp)
add_library(erythro_cli STATIC ${ERYTHRO_CLI_SOURCES})
target_link_libraries(erythro_cli PUBLIC erythro_lib CLI11::CLI11 PRIVATE erythro_options)
add_executable(erythro ${CMAKE_SOURCE_DIR}/apps/main.cpp)
target_link_libraries(erythro PRIVATE erythro_cli erythro_options)

if(ERYTHRO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE ERYTHRO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(erythro_tests ${ERYTHRO_TEST_SOURCES})
  target_include_directories(erythro_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/apps)
  target_compile_definitions(erythro_tests PRIVATE
    ERYTHRO_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
    ERYTHRO_CLI_PATH="$<TARGET_FILE:erythro>")
  target_link_libraries(erythro_tests PRIVATE erythro_cli erythro_lib GTest::gtest GTest::gtest_main SQLite::SQLite3 erythro_options)
  add_dependencies(erythro_tests erythro)
  include(GoogleTest)
  gtest_discover_tests(erythro_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_test(NAME ShippedFiles.EveryStudyAndCalibrationFileIsValid
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/study/shipped_files_test.sh $<TARGET_FILE:erythro> ${CMAKE_SOURCE_DIR})
  set_tests_properties(ShippedFiles.EveryStudyAndCalibrationFileIsValid PROPERTIES TIMEOUT 300)
  add_test(NAME Architecture.IncludesGoDownTheLayers
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/architecture/layers_test.sh ${CMAKE_SOURCE_DIR})
  # The reports in a real browser (headless Chromium); skipped (77) without Chromium or
  # web/node_modules unless ERYTHRO_REQUIRE_BROWSER=1 (CI).
  add_test(NAME Report.RendersInHeadlessChromiumAndBrokenReportsFail
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/browser_test.sh $<TARGET_FILE:erythro> ${CMAKE_SOURCE_DIR}/web
                   ${CMAKE_BINARY_DIR}/browser-test)
  set_tests_properties(Report.RendersInHeadlessChromiumAndBrokenReportsFail PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME Report.CommittedBundleMatchesItsSources
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/bundle_test.sh ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/bundle-test)
  set_tests_properties(Report.CommittedBundleMatchesItsSources PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME MpiSweep.SameResultsAsLocal
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/study/mpi_sweep_test.sh $<TARGET_FILE:erythro> ${MPIEXEC_EXECUTABLE})
    set_tests_properties(MpiSweep.SameResultsAsLocal PROPERTIES TIMEOUT 600)
  endif()
endif()

if(ERYTHRO_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ERYTHRO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB ERYTHRO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(erythro_bench ${ERYTHRO_BENCH_SOURCES})
  target_link_libraries(erythro_bench PRIVATE erythro_lib benchmark::benchmark benchmark::benchmark_main erythro_options)
endif()
