# The layer and citation check (ctest: `layers`), run as
#   cmake -DSOURCE_DIR=<checkout> -P tests/check_layers.cmake
# It fails, printing file:line of every offence, when
#  - a file includes a project header (`#include "..."`) from a layer above its own
#    (docs/architecture.md#layers): model/ includes only model/; references/ model/ and itself;
#    bench/ (the case API) references/ and model/; reports/ bench/ and below; the cases
#    (verification/ validation/ calibration/ uncertainty/) each other, reports/ and below, never
#    harness/; third-party headers (`#include <...>`) are fine;
#  - the code cites a ticket or an outside document ("issue <n>", "issue #", "the issue's",
#    DESIGN.md, wheelset-equations.md) instead of docs/ or the paper: a clone of the repository
#    has neither (docs/architecture.md#citations);
#  - the code cites a section of docs/ (`docs/modelling.md#wheel-flat`) that no heading there has.
# Scanned for citations: model/ bench/ harness/ reports/ verification/ validation/ calibration/
# uncertainty/ tests/ fuzz/ cmake/ .ci/, the *.cpp, *.hpp and *.py files of references/, CMakeLists.txt and railvv.
# Not scanned: docs/ and README.md (the pages cited, not code) and the data of references/ (check
# tables, profiles), whose provenance may name where a value came from.
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers.cmake: pass -DSOURCE_DIR=<the repository root>")
endif()

set(offences 0)

# Appends "file:line: what: text" for every line of `file` that matches `regex` and, when
# `exclude` is not empty, does not match `exclude`.
function(scan file regex exclude what)
  file(STRINGS "${file}" hits REGEX "${regex}" ENCODING UTF-8)
  if(NOT hits)
    return()
  endif()
  file(READ "${file}" rest)
  set(consumed 0)
  foreach(hit IN LISTS hits)
    # A line holding ';' arrives as several list items; each is searched on its own.
    if(NOT hit MATCHES "${regex}")
      continue()
    endif()
    if(NOT exclude STREQUAL "" AND hit MATCHES "${exclude}")
      continue()
    endif()
    string(FIND "${rest}" "${hit}" at)
    set(line "?")
    if(at GREATER_EQUAL 0)
      string(SUBSTRING "${rest}" 0 ${at} before)
      string(REGEX MATCHALL "\n" newlines "${before}")
      list(LENGTH newlines n)
      math(EXPR line "${consumed} + ${n} + 1")
      math(EXPR consumed "${consumed} + ${n}")
      string(LENGTH "${hit}" len)
      math(EXPR cut "${at} + ${len}")
      string(SUBSTRING "${rest}" ${cut} -1 rest)
    endif()
    file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
    string(STRIP "${hit}" shown)
    message("${relative}:${line}: ${what}: ${shown}")
    math(EXPR offences "${offences} + 1")
  endforeach()
  set(offences ${offences} PARENT_SCOPE)
endfunction()

# 1. Includes point down the layers (docs/architecture.md#layers): each folder includes project
# headers (`#include "..."`) only from itself and the folders below it. Third-party headers
# (`#include <...>`) are fine everywhere. harness/, tests/ and fuzz/ sit on top and may include
# any of these.
set(case_folders verification validation calibration uncertainty)
set(layer_model "model")
set(layer_references "references;model")
set(layer_bench "bench;references;model")
set(layer_reports "reports;bench;references;model")
set(layer_cases "${case_folders};reports;bench;references;model")
set(model_files "")
foreach(layer model references bench reports cases)
  if(layer STREQUAL "cases")
    set(dirs ${case_folders})
  else()
    set(dirs ${layer})
  endif()
  list(JOIN layer_${layer} "|" allowed)
  list(JOIN layer_${layer} "/, " shown)
  foreach(dir IN LISTS dirs)
    file(GLOB_RECURSE layer_files "${SOURCE_DIR}/${dir}/*.hpp" "${SOURCE_DIR}/${dir}/*.cpp"
      "${SOURCE_DIR}/${dir}/*.h")
    if(dir STREQUAL "model")
      set(model_files ${layer_files})
    endif()
    foreach(f IN LISTS layer_files)
      scan("${f}" "^[ \t]*#[ \t]*include[ \t]*\"" "^[ \t]*#[ \t]*include[ \t]*\"(${allowed})/"
        "${dir}/ includes a header from above its layer (allowed: ${shown}/)")
    endforeach()
  endforeach()
endforeach()

# 2. No citation of tickets or outside design documents in the code.
set(cited "[Ii]ssue [0-9]|[Ii]ssue #|[Tt]he issue's|DESIGN\\.md|wheelset-equations\\.md")
set(code_files "${SOURCE_DIR}/CMakeLists.txt" "${SOURCE_DIR}/railvv")
foreach(dir model bench harness reports verification validation calibration uncertainty tests fuzz cmake .ci)
  file(GLOB_RECURSE in_dir "${SOURCE_DIR}/${dir}/*")
  list(APPEND code_files ${in_dir})
endforeach()
file(GLOB_RECURSE reference_code "${SOURCE_DIR}/references/*.cpp" "${SOURCE_DIR}/references/*.hpp"
  "${SOURCE_DIR}/references/*.py")
list(APPEND code_files ${reference_code})
foreach(f IN LISTS code_files)
  if(EXISTS "${f}" AND NOT IS_DIRECTORY "${f}" AND NOT f MATCHES "/check_layers\\.cmake$")
    scan("${f}" "${cited}" "" "cites an issue or an outside document (cite docs/ or the paper)")
  endif()
endforeach()

# 3. Every docs/<page>.md#<anchor> the code cites names a heading of that page (GitHub's anchors:
# lower case, punctuation dropped, spaces as hyphens), so that a renamed section is caught.
set(anchors "")
file(GLOB pages "${SOURCE_DIR}/docs/*.md")
foreach(page IN LISTS pages)
  get_filename_component(page_name "${page}" NAME)
  file(STRINGS "${page}" headings REGEX "^#+ " ENCODING UTF-8)
  foreach(heading IN LISTS headings)
    string(REGEX REPLACE "^#+ +" "" anchor "${heading}")
    string(STRIP "${anchor}" anchor)
    string(TOLOWER "${anchor}" anchor)
    string(REGEX REPLACE "[^a-z0-9 _-]" "" anchor "${anchor}")
    string(REPLACE " " "-" anchor "${anchor}")
    list(APPEND anchors "docs/${page_name}#${anchor}")
  endforeach()
endforeach()
set(cite "docs/[a-z_-]+\\.md#[a-z0-9_-]+")
foreach(f IN LISTS code_files)
  if(EXISTS "${f}" AND NOT IS_DIRECTORY "${f}")
    file(STRINGS "${f}" lines REGEX "${cite}" ENCODING UTF-8)
    set(missing "")
    foreach(line IN LISTS lines)
      string(REGEX MATCHALL "${cite}" refs "${line}")
      foreach(ref IN LISTS refs)
        if(NOT ref IN_LIST anchors AND NOT ref IN_LIST missing)
          list(APPEND missing "${ref}")
        endif()
      endforeach()
    endforeach()
    foreach(ref IN LISTS missing)
      string(REPLACE "." "\\." ref_regex "${ref}")
      scan("${f}" "${ref_regex}([^a-z0-9_-]|$)" "" "cites a docs/ section that does not exist")
    endforeach()
  endif()
endforeach()

if(offences GREATER 0)
  message(FATAL_ERROR "check_layers: ${offences} offence(s) above")
endif()
list(LENGTH model_files n_model)
list(LENGTH code_files n_code)
list(LENGTH anchors n_anchors)
message("check_layers: ${n_model} model/ files and the layers above include only headers of their layer or below; ${n_code} files cite no issue or outside document and only existing docs/ sections (${n_anchors} headings)")
