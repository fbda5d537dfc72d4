# railvv: verification-and-validation bench for wheelset-track interaction in curves.
# Libraries, in dependency order (arrows point one way):
#   railvv_model      model/**            the physics; no harness, report or reference headers
#   railvv_references references/*.cpp   reference-table reader (check tables with provenance)
#   railvv_reports    reports/*.cpp       gnuplot-iostream figures, JSON, JUnit, Markdown, HTML
#   railvv_cases      verification/ validation/ calibration/ (+ harness/case.cpp, the case API)
#   railvv_harness    harness/*.cpp       registry, runner, command line
# and the executable build/railvv. Each tests/test_<part>.cpp is one Boost.Test executable.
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

# Warnings for our code only; third-party headers are included as SYSTEM by their imported targets.
add_library(railvv_warnings INTERFACE)
target_compile_options(railvv_warnings INTERFACE -Wall -Wextra)
add_library(railvv_paths INTERFACE)
target_include_directories(railvv_paths INTERFACE ${PROJECT_SOURCE_DIR})
# Where decks find the shipped data (references/, validation/cases/): the source tree.
target_compile_definitions(railvv_paths INTERFACE RAILVV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB_RECURSE RAILVV_MODEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/model/*.cpp)
add_library(railvv_model STATIC ${RAILVV_MODEL_SOURCES})
target_link_libraries(railvv_model PUBLIC railvv_paths Eigen3::Eigen Spectra::Spectra
  tomlplusplus::tomlplusplus Boost::headers railvv_fccp NLopt::nlopt PRIVATE railvv_warnings)

file(GLOB RAILVV_REFERENCE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/references/*.cpp)
add_library(railvv_references STATIC ${RAILVV_REFERENCE_SOURCES})
target_link_libraries(railvv_references PUBLIC railvv_paths railvv_fccp PRIVATE railvv_warnings)

file(GLOB RAILVV_REPORT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reports/*.cpp)
add_library(railvv_reports STATIC ${RAILVV_REPORT_SOURCES})
target_link_libraries(railvv_reports PUBLIC railvv_paths nlohmann_json::nlohmann_json
  PRIVATE railvv_model railvv_gnuplot railvv_warnings)

file(GLOB_RECURSE RAILVV_CASE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/verification/*.cpp ${PROJECT_SOURCE_DIR}/validation/*.cpp
  ${PROJECT_SOURCE_DIR}/calibration/*.cpp)
add_library(railvv_cases STATIC ${PROJECT_SOURCE_DIR}/harness/case.cpp ${RAILVV_CASE_SOURCES})
target_link_libraries(railvv_cases PUBLIC railvv_model railvv_references railvv_reports
  Ceres::ceres NLopt::nlopt PRIVATE railvv_warnings)

file(GLOB_RECURSE RAILVV_HARNESS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/*.cpp)
list(REMOVE_ITEM RAILVV_HARNESS_SOURCES ${PROJECT_SOURCE_DIR}/harness/case.cpp
  ${PROJECT_SOURCE_DIR}/harness/main.cpp)
add_library(railvv_harness STATIC ${RAILVV_HARNESS_SOURCES})
target_link_libraries(railvv_harness PUBLIC railvv_cases CLI11::CLI11 Threads::Threads
  PRIVATE railvv_warnings)

add_executable(railvv harness/main.cpp)
target_link_libraries(railvv PRIVATE railvv_harness railvv_warnings)

enable_testing()
file(GLOB RAILVV_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
foreach(test_source ${RAILVV_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE railvv_harness Boost::unit_test_framework railvv_warnings)
  target_compile_definitions(${test_name} PRIVATE BOOST_TEST_DYN_LINK
    RAILVV_BINARY=\"$<TARGET_FILE:railvv>\")
  add_dependencies(${test_name} railvv)
  # One ctest test per top-level Boost.Test suite (written at the start of a line; nested suites
  # are indented), so that ctest lists every suite. Editing the file re-reads its suites.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${test_source})
  file(STRINGS ${test_source} suite_lines REGEX "^BOOST_AUTO_TEST_SUITE\\(")
  foreach(line ${suite_lines})
    string(REGEX REPLACE "^BOOST_AUTO_TEST_SUITE\\(([A-Za-z0-9_]+).*" "\\1" suite "${line}")
    add_test(NAME ${test_name}/${suite}
      COMMAND ${test_name} --run_test=${suite} --log_level=test_suite --report_level=short)
  endforeach()
  if(NOT suite_lines)
    add_test(NAME ${test_name} COMMAND ${test_name} --log_level=test_suite --report_level=short)
  endif()
endforeach()
