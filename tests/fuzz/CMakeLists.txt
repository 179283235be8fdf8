# tests/fuzz/: libFuzzer targets for the text label parsers and MAT-file reading. The project builds
# with g++, so these are built by clang++ directly (custom commands over the parser sources only, no
# PCL or OpenCV) and only when clang++ is found; each runs for a bounded time as a ctest test, from a
# fixed seed so that a failure in CI can be replayed.
find_program(HF_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT HF_CLANGXX)
  message(STATUS "clang++ not found: fuzz targets are not built")
  return()
endif()
# clang without its sanitizer runtime (libclang-rt-dev) cannot link a fuzzer: check once, skip if so.
set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
execute_process(COMMAND ${HF_CLANGXX} -fsanitize=fuzzer,address ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_rc EQUAL 0)
  message(STATUS "${HF_CLANGXX} cannot link a libFuzzer target (libclang-rt-dev missing?): fuzz targets are not built")
  return()
endif()
set(HF_FUZZ_SECONDS 120 CACHE STRING "Upper bound on the time each fuzz target runs as a test")
set(HF_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzz target tries as a test (from seed 1)")

set(src ${PROJECT_SOURCE_DIR}/datasets)
set(HF_FUZZ_FLAGS -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -I${PROJECT_SOURCE_DIR})
foreach(dir ${EIGEN3_INCLUDE_DIRS})
  list(APPEND HF_FUZZ_FLAGS -isystem ${dir})
endforeach()

# hf_fuzzer(<name> SOURCES ... LIBS ...): build/fuzz/fuzz_<name>, seeded from corpus/<name>.
function(hf_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  set(out ${CMAKE_BINARY_DIR}/fuzz/fuzz_${name})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/fuzz/corpus_${name}
    COMMAND ${HF_CLANGXX} ${HF_FUZZ_FLAGS} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp ${F_SOURCES} -o ${out} ${F_LIBS}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp ${F_SOURCES}
    COMMENT "clang++ libFuzzer target fuzz_${name}" VERBATIM)
  add_custom_target(fuzz_${name}_build ALL DEPENDS ${out})
  # An input is a finding when it takes over 10 s (the MAT inputs take ~1 ms; before the structure
  # check some took a minute under ASan) or one allocation asks for over 512 MB (matio allocating what
  # a corrupt 1 KB file declared).
  # The writable corpus folder starts empty on every run: with a fixed seed and run count the
  # test then replays the same inputs each time (a failure in CI reproduces exactly).
  add_test(NAME fuzz_${name}_corpus
           COMMAND sh -c "rm -rf '${CMAKE_BINARY_DIR}/fuzz/corpus_${name}' && mkdir -p '${CMAKE_BINARY_DIR}/fuzz/corpus_${name}'")
  set_tests_properties(fuzz_${name}_corpus PROPERTIES FIXTURES_SETUP fuzz_${name}_corpus LABELS fuzz)
  add_test(NAME fuzz_${name}
           COMMAND ${out} -seed=1 -runs=${HF_FUZZ_RUNS} -max_total_time=${HF_FUZZ_SECONDS} -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10
                   -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/ ${CMAKE_BINARY_DIR}/fuzz/corpus_${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 300 LABELS fuzz FIXTURES_REQUIRED fuzz_${name}_corpus)
endfunction()

hf_fuzzer(icvl_labels SOURCES ${src}/icvl_labels.cpp ${src}/label_text.cpp LIBS -lfmt)
hf_fuzzer(cvar_labels SOURCES ${src}/cvar_labels.cpp ${src}/label_text.cpp ${src}/physical_limits.cpp LIBS -lfmt)
hf_fuzzer(dexter1_labels SOURCES ${src}/dexter1_labels.cpp ${src}/label_text.cpp LIBS -lfmt)
hf_fuzzer(mat_file SOURCES ${src}/mat_file.cpp ${src}/mat_file_check.cpp ${src}/mat_file_bytes.cpp ${src}/nyu_labels.cpp ${src}/camera.cpp LIBS -lmatio -lz -lfmt)
# The runtime reader's loader, seeded with the hand-built exported model (its bytes are checked
# against the exporter by RuntimeExport.TheFuzzSeedIsTheHandBuiltExportOfThisFormat).
hf_fuzzer(runtime_loader)
