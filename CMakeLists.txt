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
# Tests and benchmarks are built where GoogleTest / Google Benchmark are installed
# (scripts/install-deps.sh --test); the README's first command needs neither. scripts/test.sh sets
# ERYTHRO_REQUIRE_TESTS, which makes each of them (and the Python package's pybind11) required.
option(ERYTHRO_REQUIRE_TESTS "Fail the configuration when a test dependency is missing" OFF)
# libFuzzer targets (fuzz/): needs clang (the `fuzz` preset: clang-14, libclang-rt-14-dev).
option(ERYTHRO_FUZZ "Build the libFuzzer targets, everything instrumented for fuzzing + ASan + UBSan" OFF)
# The Python package (python/): pybind11 + numpy from Debian (pybind11-dev, python3-dev,
# python3-numpy); built when pybind11 is found, not with the sanitizers (a module would need the
# interpreter preloaded with their runtimes).
option(ERYTHRO_PYTHON "Build the Python package erythro (build/<preset>/python) when pybind11 is found" ON)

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
# libpng (Debian libpng-dev, which librsvg2-dev's cairo pulls in): encodes those PNGs.
find_package(PNG REQUIRED)

set(ERYTHRO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)

add_library(erythro_options INTERFACE)
target_compile_options(erythro_options INTERFACE ${ERYTHRO_WARNINGS})
# No errno from the math functions (erythro never reads it after one) and no floating-point traps
# (erythro enables none): sqrt compiles to one instruction and the batched element loops, whose
# selects compute both sides, vectorise (src/energy/element_batch.hpp). Neither changes a result.
# No FMA contraction: a kernel gives the same bits whatever instructions the compiler picks.
target_compile_options(erythro_options INTERFACE -fno-math-errno -fno-trapping-math -ffp-contract=off)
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
  PRIVATE tomlplusplus::tomlplusplus SQLite::SQLite3 Ceres::ceres PkgConfig::RSVG PNG::PNG erythro_options)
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

if(ERYTHRO_PYTHON AND NOT ERYTHRO_SANITIZE AND NOT ERYTHRO_FUZZ)
  # Debian's interpreter, whose headers python3-dev installs (not another python3 first on PATH).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(ERYTHRO_REQUIRE_TESTS)
    find_package(pybind11 2.10 CONFIG REQUIRED)
  else()
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  # The module links the library and the commands: both position-independent. Without semantic
  # interposition g++ inlines and optimises across the library's functions as in a plain -fPIE
  # build (measured: docs/performance.md, "Python").
  set_target_properties(erythro_lib erythro_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(erythro_lib PRIVATE -fno-semantic-interposition)
  target_compile_options(erythro_cli PRIVATE -fno-semantic-interposition)
  file(GLOB ERYTHRO_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/src/*.cpp)
  pybind11_add_module(_erythro NO_EXTRAS ${ERYTHRO_PY_SOURCES})
  target_include_directories(_erythro PRIVATE ${CMAKE_SOURCE_DIR}/apps)
  target_link_libraries(_erythro PRIVATE erythro_cli erythro_lib erythro_options)
  set(ERYTHRO_PY_DIR ${CMAKE_BINARY_DIR}/python/erythro)
  set_target_properties(_erythro PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ERYTHRO_PY_DIR} CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON)
  # The package's Python files beside the module: PYTHONPATH=build/<preset>/python python3.
  file(GLOB ERYTHRO_PY_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/erythro/*)
  set(ERYTHRO_PY_COPIES)
  foreach(f ${ERYTHRO_PY_FILES})
    get_filename_component(name ${f} NAME)
    add_custom_command(OUTPUT ${ERYTHRO_PY_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${ERYTHRO_PY_DIR}/${name}
                       DEPENDS ${f} VERBATIM)
    list(APPEND ERYTHRO_PY_COPIES ${ERYTHRO_PY_DIR}/${name})
  endforeach()
  add_custom_target(erythro_python ALL DEPENDS ${ERYTHRO_PY_COPIES} _erythro)
  # cmake --install: the package into Python's site directory under the install prefix, e.g.
  # lib/python3.11/dist-packages (Debian's scheme names it below "local/", which the prefix
  # /usr/local already is: dropped, so that --prefix /usr/local lands where Python looks).
  execute_process(COMMAND ${Python_EXECUTABLE} -c
                  "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'); print(p[len('local/'):] if p.startswith('local/') else p)"
                  OUTPUT_VARIABLE ERYTHRO_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ERYTHRO_PYTHON_INSTALL_DIR ${ERYTHRO_PY_SITE} CACHE STRING "where cmake --install puts the erythro package (below the prefix)")
  install(DIRECTORY ${ERYTHRO_PY_DIR} DESTINATION ${ERYTHRO_PYTHON_INSTALL_DIR})
  install(TARGETS erythro RUNTIME DESTINATION bin)
  message(STATUS "erythro: Python package with ${Python_EXECUTABLE} (${Python_VERSION}) into ${ERYTHRO_PY_DIR}")
elseif(ERYTHRO_PYTHON AND NOT ERYTHRO_SANITIZE AND NOT ERYTHRO_FUZZ)
  message(STATUS "erythro: no pybind11 (Debian pybind11-dev, python3-dev): the Python package is not built")
endif()

# A test dependency: required under ERYTHRO_REQUIRE_TESTS; otherwise, when missing, the part that
# needs it (the option SWITCH) is switched off for this configuration, with a message.
macro(erythro_test_dependency PACKAGE SWITCH WHAT PART)
  if(${SWITCH})
    if(ERYTHRO_REQUIRE_TESTS)
      find_package(${PACKAGE} REQUIRED)
    else()
      find_package(${PACKAGE} QUIET)
      if(NOT ${PACKAGE}_FOUND)
        message(STATUS "erythro: no ${WHAT}: ${PART} are not built (bash scripts/install-deps.sh --test)")
        set(${SWITCH} OFF)
      endif()
    endif()
  endif()
endmacro()

erythro_test_dependency(GTest ERYTHRO_BUILD_TESTS "GoogleTest (libgtest-dev)" "the tests")
if(ERYTHRO_BUILD_TESTS)
  enable_testing()
  file(GLOB_RECURSE ERYTHRO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(erythro_tests ${ERYTHRO_TEST_SOURCES})
  target_include_directories(erythro_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/apps)
  # tests/minimize/supernodal_solve_test.cpp factorises with CHOLMOD itself.
  target_include_directories(erythro_tests SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_compile_definitions(erythro_tests PRIVATE
    ERYTHRO_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
    ERYTHRO_CLI_PATH="$<TARGET_FILE:erythro>")
  target_link_libraries(erythro_tests PRIVATE erythro_cli erythro_lib GTest::gtest GTest::gtest_main SQLite::SQLite3 ${CHOLMOD_LIBRARY} erythro_options)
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
  if(pybind11_FOUND)
    # The Python package's tests (python/tests, pytest: Debian python3-pytest).
    add_test(NAME Python.PackageTests
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
    set_tests_properties(Python.PackageTests PROPERTIES TIMEOUT 600
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ERYTHRO_CLI=$<TARGET_FILE:erythro>")
    # The example notebooks (examples/*.ipynb), executed with Jupyter (Debian jupyter-nbconvert,
    # python3-ipykernel, python3-matplotlib), each saving its figure into build/<preset>/examples.
    find_program(ERYTHRO_JUPYTER jupyter)
    if(ERYTHRO_REQUIRE_TESTS AND NOT ERYTHRO_JUPYTER)
      message(FATAL_ERROR "jupyter not found (bash scripts/install-deps.sh --test installs jupyter-nbconvert)")
    endif()
    if(ERYTHRO_JUPYTER)
      add_test(NAME Examples.NotebooksExecute
               COMMAND bash ${CMAKE_SOURCE_DIR}/tests/examples/notebooks_test.sh ${CMAKE_SOURCE_DIR}
                       ${CMAKE_BINARY_DIR}/python $<TARGET_FILE:erythro> ${CMAKE_BINARY_DIR}/examples)
      set_tests_properties(Examples.NotebooksExecute PROPERTIES TIMEOUT 900)
    endif()
  endif()
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME MpiSweep.SameResultsAsLocal
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/study/mpi_sweep_test.sh $<TARGET_FILE:erythro> ${MPIEXEC_EXECUTABLE})
    set_tests_properties(MpiSweep.SameResultsAsLocal PROPERTIES TIMEOUT 600)
  endif()
endif()

if(ERYTHRO_FUZZ)
  add_subdirectory(fuzz)
endif()

erythro_test_dependency(benchmark ERYTHRO_BUILD_BENCHMARKS "Google Benchmark (libbenchmark-dev)" "the benchmarks")
if(ERYTHRO_BUILD_BENCHMARKS)
  file(GLOB ERYTHRO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(erythro_bench ${ERYTHRO_BENCH_SOURCES})
  # BM_PreconditionerSolve (bench/energy_bench.cpp) factorises with CHOLMOD itself.
  target_include_directories(erythro_bench SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(erythro_bench PRIVATE erythro_lib benchmark::benchmark benchmark::benchmark_main ${CHOLMOD_LIBRARY} erythro_options)
endif()
