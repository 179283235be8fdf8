# tests/models/runtime/: the runtime reader against the toolchain, its loader on hostile files, the
# exporter; the reader alone under ASan + UBSan; the example program on an exported model.
handforge_test(hf_runtime_tests
  SOURCES test_runtime_matches_toolchain.cpp test_random_trees.cpp test_hostile_files.cpp test_export.cpp toy_runtime_model.cpp hand_built_forest.cpp
          ${PROJECT_SOURCE_DIR}/tests/models/forest/toy_hand_pack.cpp
  LIBS hf_runtime_export hf_predict hfrt CLI11::CLI11)
target_compile_definitions(hf_runtime_tests PRIVATE HF_RUNTIME_SEED_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/runtime_loader")

# The files the fixtures below share (toy model, its export, a toy frame as PNG and raw uint16).
add_executable(hfrt_write_toy_files write_toy_runtime_files.cpp toy_runtime_model.cpp hand_built_forest.cpp
               ${PROJECT_SOURCE_DIR}/tests/models/forest/toy_hand_pack.cpp)
handforge_target_options(hfrt_write_toy_files)
target_link_libraries(hfrt_write_toy_files PRIVATE hf_runtime_export opencv_imgcodecs)
set(HF_RUNTIME_TOY_DIR ${CMAKE_BINARY_DIR}/runtime_toy)
add_test(NAME runtime.toy_files COMMAND hfrt_write_toy_files ${HF_RUNTIME_TOY_DIR})
set_tests_properties(runtime.toy_files PROPERTIES FIXTURES_SETUP runtime_toy_files)

# The reader alone under ASan + UBSan: C++17 -pedantic, the standard library and nothing else.
add_executable(hfrt_sanitized runtime_sanitized.cpp ${PROJECT_SOURCE_DIR}/models/runtime/handforge_runtime_c.cpp)
set_target_properties(hfrt_sanitized PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(hfrt_sanitized PRIVATE ${PROJECT_SOURCE_DIR}/models/runtime)
target_compile_options(hfrt_sanitized PRIVATE -Wall -Wextra -Werror -pedantic -O1 -g -fno-omit-frame-pointer
                       -fsanitize=address,undefined -fno-sanitize-recover=all)
target_link_options(hfrt_sanitized PRIVATE -fsanitize=address,undefined)
add_test(NAME runtime.sanitized_reader
         COMMAND hfrt_sanitized ${HF_RUNTIME_TOY_DIR}/toy_rdf.hfrt ${HF_RUNTIME_TOY_DIR}/toy_frame.u16 320 240)
set_tests_properties(runtime.sanitized_reader PROPERTIES FIXTURES_REQUIRED runtime_toy_files TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "hostile variants handled")

# hf-export itself: writes the file, refuses to overwrite the model.
add_test(NAME runtime.hf_export_writes
         COMMAND hf-export --model ${HF_RUNTIME_TOY_DIR}/toy_rdf.h5 --out ${HF_RUNTIME_TOY_DIR}/command.hfrt --filter-radius-mm 6)
set_tests_properties(runtime.hf_export_writes PROPERTIES FIXTURES_REQUIRED runtime_toy_files PASS_REGULAR_EXPRESSION "wrote")
add_test(NAME runtime.hf_export_refuses_the_model_as_out
         COMMAND hf-export --model ${HF_RUNTIME_TOY_DIR}/toy_rdf.h5 --out ${HF_RUNTIME_TOY_DIR}/toy_rdf.h5)
set_tests_properties(runtime.hf_export_refuses_the_model_as_out PROPERTIES FIXTURES_REQUIRED runtime_toy_files
                     PASS_REGULAR_EXPRESSION "--out .*toy_rdf.h5.*--model")

# The example program on the toy frame.
if(TARGET hfrt_print_parts)
  add_test(NAME runtime.example_prints_parts_and_joints
           COMMAND hfrt_print_parts ${HF_RUNTIME_TOY_DIR}/toy_rdf.hfrt ${HF_RUNTIME_TOY_DIR}/toy_frame.png 240.99 240.96 160 120)
  set_tests_properties(runtime.example_prints_parts_and_joints PROPERTIES FIXTURES_REQUIRED runtime_toy_files
                       PASS_REGULAR_EXPRESSION "hand pixels of 320 x 240.*joint 20: ")
endif()

# The C API from a C99 program that links hfrt alone (and the C++ and maths runtimes it needs).
add_executable(hfrt_from_c runtime_from_c.c)
set_target_properties(hfrt_from_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_compile_options(hfrt_from_c PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(hfrt_from_c PRIVATE hfrt m)
add_test(NAME runtime.c_api_from_c
         COMMAND hfrt_from_c ${HF_RUNTIME_TOY_DIR}/toy_rdf.hfrt ${HF_RUNTIME_TOY_DIR}/toy_frame.u16 320 240)
set_tests_properties(runtime.c_api_from_c PROPERTIES FIXTURES_REQUIRED runtime_toy_files
                     PASS_REGULAR_EXPRESSION "from C: [1-9][0-9]* hand pixels, 21 joints, 17 classes.*junk: format: runtime model")
