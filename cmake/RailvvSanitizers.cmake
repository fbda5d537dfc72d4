# The checked build: AddressSanitizer + UndefinedBehaviorSanitizer over every target, and the
# libFuzzer targets of fuzz/ in the same folder, so that one extra build serves both
# `./railvv test --sanitize` and `./railvv fuzz`. The launcher configures it in build-sanitize/:
#   cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DRAILVV_SANITIZE=ON
# Any finding aborts the process (no recovery), so a ctest test or a fuzz run fails on it.
# RAILVV_SANITIZERS=undefined gives the UBSan-only build that `./railvv fuzz --campaign` runs the
# fast-cpp-csv-parser readers' targets in (fuzz/campaign says why).
option(RAILVV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer and the fuzz targets (clang)" OFF)
set(RAILVV_SANITIZERS "address,undefined" CACHE STRING "The -fsanitize= list of the RAILVV_SANITIZE build")
if(NOT RAILVV_SANITIZE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "railvv: RAILVV_SANITIZE needs clang (libFuzzer); configure with "
    "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang libclang-rt-14-dev)")
endif()

# -O1 keeps the instrumented suite fast enough for CI while leaving the stack traces readable;
# NDEBUG stays as in the release build so that the sanitizers check the code that ships.
set(railvv_sanitize_flags -fsanitize=${RAILVV_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${railvv_sanitize_flags})
add_link_options(${railvv_sanitize_flags})

# Coverage feedback for libFuzzer, in the libraries that hold the readers of outside data only:
# the tests link the same libraries, and instrumenting the rest would only slow them down.
function(railvv_fuzz_instrument)
  foreach(target ${ARGN})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endfunction()
