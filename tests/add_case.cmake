# Adding a case, done as docs/cases.md#adding-a-case says (ctest: `add_case`), run as
#   cmake -DSOURCE_DIR=<checkout> -DWORK_DIR=<scratch folder> -P tests/add_case.cmake
# It copies the source tree into WORK_DIR, adds to verification/signal_cases.cpp one function and
# one row of its table, writes one references/<id>.csv, and nothing else: no list, no header, no
# CMake edit. It then builds `railvv` there and fails unless `railvv list` shows the new case and
# `railvv bench --only <id>` runs it and passes. The scratch build compiles only the edited file,
# the generated case list and the version stamp when ccache holds the rest (CMakeLists.txt: ccache).
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE_DIR OR NOT WORK_DIR)
  message(FATAL_ERROR "add_case.cmake: pass -DSOURCE_DIR=<the repository root> -DWORK_DIR=<a scratch folder>")
endif()

set(id "verification/signal/scratch-sine-rms")
set(src "${WORK_DIR}/src")
set(build "${src}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${src}")
foreach(entry bench calibration cmake harness model references reports tests uncertainty validation
        verification CMakeLists.txt)
  file(COPY "${SOURCE_DIR}/${entry}" DESTINATION "${src}")
endforeach()

# 1. One function in the topic file.
set(topic_file "${src}/verification/signal_cases.cpp")
file(READ "${topic_file}" text)
set(function_anchor "}  // namespace\n\nharness::CaseTable signal_cases() {\n  return {\n")
string(FIND "${text}" "${function_anchor}" at)
if(at LESS 0)
  message(FATAL_ERROR "add_case: ${topic_file} no longer ends its cases with the table signal_cases(); update this test")
endif()
string(REPLACE "${function_anchor}" "harness::Outcome scratch_sine_rms(const harness::CaseContext&) {
  // The RMS of a sine sampled over whole periods is its amplitude over sqrt(2).
  const double amplitude = 2.5;
  const int n = 1000, periods = 10;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = amplitude * std::sin(2.0 * M_PI * periods * i / n);
    sum_sq += x * x;
  }
  harness::Outcome out;
  out.measure(\"rms\", std::sqrt(sum_sq / n), amplitude / std::sqrt(2.0));
  return out;
}

${function_anchor}" text "${text}")
# 2. One row in that file's table.
string(REPLACE "${function_anchor}" "${function_anchor}      {\"${id}\", \"Scratch: RMS of a sampled sine\", true, scratch_sine_rms},\n"
  text "${text}")
file(WRITE "${topic_file}" "${text}")
# 3. One check table.
file(WRITE "${src}/references/${id}.csv" "# references: analytic
# Scratch case of tests/add_case.cmake: the RMS of a sine over whole periods against A/sqrt(2).
quantity,unit,reference,abs_tol,rel_tol,rationale,provenance
rms,-,closed-form,,1e-12,\"round-off of a 1000-term sum\",\"closed form: mean square A^2/2 of a sine\"
")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "add_case: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

run("configure" ${CMAKE_COMMAND} -S "${src}" -B "${build}" -DCMAKE_BUILD_TYPE=Release)
run("build" ${CMAKE_COMMAND} --build "${build}" --target railvv -j2)
run("railvv list" "${build}/railvv" list)
string(FIND "${out}" "${id}  [verification, quick]  Scratch: RMS of a sampled sine" listed)
if(listed LESS 0)
  message(FATAL_ERROR "add_case: `railvv list` does not show ${id}:\n${out}")
endif()
run("railvv bench --only ${id}" "${build}/railvv" bench --only "${id}" --no-figures --report "${WORK_DIR}/report")
if(NOT out MATCHES "PASS +${id}")
  message(FATAL_ERROR "add_case: `railvv bench --only ${id}` did not pass it:\n${out}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
message("add_case: ${id} added with one function, one table row and one check table; listed and passed")
