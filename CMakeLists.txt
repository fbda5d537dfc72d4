# railvv: verification-and-validation bench for wheelset-track interaction in curves.
# Libraries, lowest first; each includes and links only those above it in this list
# (docs/architecture.md#layers; tests/check_layers.cmake fails on an include that points up):
#   railvv_model       model/**           the physics, the deck reader, file I/O; nothing else of the project
#   railvv_references  references/*.cpp   reference-table reader (check tables with provenance)
#   railvv_bench_core  bench/*.cpp        the case API: case, result, registry, checks, number format
#   railvv_reports     reports/*.cpp      gnuplot-iostream figures, JSON, JUnit, Markdown, HTML
#   railvv_cases       verification/ validation/ calibration/ (the cases) and uncertainty/ (sweep
#                      designs, input ranges, the cases' bands)
#   railvv_harness     harness/**         runner, commands, sweeps (Open MPI), perf, and the lists
#                      of every case table and benchmark, generated below from the files found
# and the executable build/railvv. Each tests/test_<part>.cpp is one Boost.Test executable.
# With -DRAILVV_SANITIZE=ON (clang; cmake/RailvvSanitizers.cmake) everything is built under
# ASan + UBSan and fuzz/ adds one libFuzzer executable per reader of outside data.
cmake_minimum_required(VERSION 3.25)
project(railvv LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/RailvvDependencies.cmake)
include(cmake/RailvvSanitizers.cmake)

# ccache, when installed (the launcher installs it): a clean checkout (CI, a second worktree)
# then compiles only what changed since any checkout on this machine last compiled it. The base
# folder makes the paths in each command relative, so one cache entry serves every checkout; for
# that, no compile command holds an absolute path of the checkout (the source folder is given to
# deck.cpp alone, and to the tests through their environment).
find_program(RAILVV_CCACHE ccache)
if(RAILVV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
    ${RAILVV_CCACHE})
endif()

# Warnings for our code only; third-party headers are included as SYSTEM by their imported targets.
add_library(railvv_warnings INTERFACE)
target_compile_options(railvv_warnings INTERFACE -Wall -Wextra)
add_library(railvv_paths INTERFACE)
target_include_directories(railvv_paths INTERFACE ${PROJECT_SOURCE_DIR})
# Where decks find the shipped data (references/, validation/cases/): the source tree.
set_source_files_properties(${PROJECT_SOURCE_DIR}/model/deck/deck.cpp PROPERTIES
  COMPILE_DEFINITIONS RAILVV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB_RECURSE RAILVV_MODEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/model/*.cpp)
add_library(railvv_model STATIC ${RAILVV_MODEL_SOURCES})
target_link_libraries(railvv_model PUBLIC railvv_paths Eigen3::Eigen Spectra::Spectra
  tomlplusplus::tomlplusplus Boost::headers railvv_fccp NLopt::nlopt PRIVATE Ceres::ceres railvv_warnings)

file(GLOB RAILVV_REFERENCE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/references/*.cpp)
add_library(railvv_references STATIC ${RAILVV_REFERENCE_SOURCES})
target_link_libraries(railvv_references PUBLIC railvv_paths railvv_fccp PRIVATE railvv_warnings)

file(GLOB RAILVV_BENCH_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
add_library(railvv_bench_core STATIC ${RAILVV_BENCH_CORE_SOURCES})
target_link_libraries(railvv_bench_core PUBLIC railvv_paths railvv_model railvv_references
  PRIVATE railvv_warnings)

file(GLOB RAILVV_REPORT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reports/*.cpp)
add_library(railvv_reports STATIC ${RAILVV_REPORT_SOURCES})
target_link_libraries(railvv_reports PUBLIC railvv_paths railvv_model railvv_bench_core nlohmann_json::nlohmann_json
  PRIVATE railvv_gnuplot railvv_warnings)

file(GLOB_RECURSE RAILVV_CASE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/verification/*.cpp ${PROJECT_SOURCE_DIR}/validation/*.cpp
  ${PROJECT_SOURCE_DIR}/calibration/*.cpp ${PROJECT_SOURCE_DIR}/uncertainty/*.cpp)
add_library(railvv_cases STATIC ${RAILVV_CASE_SOURCES})
target_link_libraries(railvv_cases PUBLIC railvv_bench_core railvv_reports
  NLopt::nlopt PRIVATE railvv_warnings)

# The bench's version (git describe), regenerated at every build, rewritten only when it changes.
set(RAILVV_VERSION_SOURCE ${PROJECT_BINARY_DIR}/generated/version.cpp)
add_custom_target(railvv_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${RAILVV_VERSION_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${RAILVV_VERSION_SOURCE})

# Every case and every benchmark, collected from the files that define them: there is no list to
# keep (docs/architecture.md#case-tables). A topic file `<kind>/<topic>[_<part>]_cases.cpp`
# defines `harness::CaseTable <file stem>()` in its kind's namespace; a perf file
# `harness/perf/<part>_perf.cpp` defines `void add_<part>_perf(harness::PerfRegistry&)`. A new
# file joins at the next build (CONFIGURE_DEPENDS). Cases are listed kind by kind in the order of
# CaseKind, files in name order, each file's cases in its table's order.
set(RAILVV_CASE_NAMESPACE_verification verification)
set(RAILVV_CASE_NAMESPACE_validation validation)
# railvv::calibration is the model's track calibration (model/calibration/).
set(RAILVV_CASE_NAMESPACE_calibration calibration_cases)
set(declarations "")
set(additions "")
foreach(kind verification validation calibration)
  file(GLOB topic_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${kind}/*_cases.cpp)
  list(SORT topic_files)
  foreach(topic_file IN LISTS topic_files)
    get_filename_component(stem ${topic_file} NAME_WE)
    string(APPEND declarations "namespace railvv::${RAILVV_CASE_NAMESPACE_${kind}} { harness::CaseTable ${stem}(); }\n")
    string(APPEND additions "  registry.add_table(\"${kind}/${stem}.cpp\", ${RAILVV_CASE_NAMESPACE_${kind}}::${stem}());\n")
  endforeach()
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/all_cases.cpp CONTENT
"// Generated by CMakeLists.txt from the topic files; add a case to its topic file's table instead.
#include \"harness/all_cases.hpp\"

${declarations}
namespace railvv::harness {

CaseRegistry all_cases() {
  CaseRegistry registry;
${additions}  return registry;
}

}  // namespace railvv::harness
" @ONLY)
set(declarations "")
set(additions "")
file(GLOB perf_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/perf/*_perf.cpp)
list(SORT perf_files)
foreach(perf_file IN LISTS perf_files)
  get_filename_component(stem ${perf_file} NAME_WE)
  string(APPEND declarations "void add_${stem}(PerfRegistry& registry);\n")
  string(APPEND additions "  add_${stem}(registry);\n")
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/all_perf.cpp CONTENT
"// Generated by CMakeLists.txt from harness/perf/*_perf.cpp; add a benchmark to its part's file instead.
#include \"harness/perf.hpp\"

namespace railvv::harness {

${declarations}
PerfRegistry all_perf() {
  PerfRegistry registry;
${additions}  return registry;
}

}  // namespace railvv::harness
" @ONLY)

file(GLOB_RECURSE RAILVV_HARNESS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/*.cpp)
list(REMOVE_ITEM RAILVV_HARNESS_SOURCES ${PROJECT_SOURCE_DIR}/harness/main.cpp)
add_library(railvv_harness STATIC ${RAILVV_HARNESS_SOURCES} ${RAILVV_VERSION_SOURCE}
  ${PROJECT_BINARY_DIR}/generated/all_cases.cpp ${PROJECT_BINARY_DIR}/generated/all_perf.cpp)
add_dependencies(railvv_harness railvv_version)
target_link_libraries(railvv_harness PUBLIC railvv_cases CLI11::CLI11 Threads::Threads MPI::MPI_CXX
  PRIVATE railvv_warnings)

if(RAILVV_SANITIZE)
  railvv_fuzz_instrument(railvv_model railvv_references railvv_bench_core)
  add_subdirectory(fuzz)
endif()

add_executable(railvv harness/main.cpp)
target_link_libraries(railvv PRIVATE railvv_harness railvv_warnings)

enable_testing()
# Layers and citations (docs/architecture.md#the-layer-check): model/ includes only model/, no code cites an issue.
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/tests/check_layers.cmake)
# docs/cases.md#adding-a-case, done in a scratch copy of the tree and built there (tests/add_case.cmake).
add_test(NAME add_case COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${PROJECT_BINARY_DIR}/add_case -P ${PROJECT_SOURCE_DIR}/tests/add_case.cmake)
set_tests_properties(add_case PROPERTIES TIMEOUT 900)
# What tests/support.hpp reads: the binary under test and the source tree (see ccache above).
set(RAILVV_TEST_ENVIRONMENT "RAILVV_BINARY=$<TARGET_FILE:railvv>;RAILVV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# A simpler, independent track code for the tests to judge (tests/independent_model/).
add_subdirectory(tests/independent_model)
list(APPEND RAILVV_TEST_ENVIRONMENT "RAILVV_INDEPENDENT_TRACK=$<TARGET_FILE:railvv_independent_track>")
file(GLOB RAILVV_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
foreach(test_source ${RAILVV_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE railvv_harness Boost::unit_test_framework railvv_warnings)
  target_compile_definitions(${test_name} PRIVATE BOOST_TEST_DYN_LINK)
  add_dependencies(${test_name} railvv)
  # One ctest test per top-level Boost.Test suite (written at the start of a line; nested suites
  # are indented), so that ctest lists every suite. Editing the file re-reads its suites.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${test_source})
  file(STRINGS ${test_source} suite_lines REGEX "^BOOST_AUTO_TEST_SUITE\\(")
  foreach(line ${suite_lines})
    string(REGEX REPLACE "^BOOST_AUTO_TEST_SUITE\\(([A-Za-z0-9_]+).*" "\\1" suite "${line}")
    add_test(NAME ${test_name}/${suite}
      COMMAND ${test_name} --run_test=${suite} --log_level=test_suite --report_level=short)
    set_tests_properties(${test_name}/${suite} PROPERTIES ENVIRONMENT "${RAILVV_TEST_ENVIRONMENT}")
  endforeach()
  if(NOT suite_lines)
    add_test(NAME ${test_name} COMMAND ${test_name} --log_level=test_suite --report_level=short)
    set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${RAILVV_TEST_ENVIRONMENT}")
  endif()
endforeach()
add_dependencies(test_independent_model railvv_independent_track)
