# tests/models/runtime/: the runtime reader against the toolchain, its loader on hostile files, the
# exporter; the reader alone under ASan + UBSan; the example program on an exported model.
handforge_test(hf_runtime_tests
  SOURCES test_runtime_matches_toolchain.cpp test_hostile_files.cpp test_export.cpp toy_runtime_model.cpp hand_built_forest.cpp
          ${PROJECT_SOURCE_DIR}/tests/models/forest/toy_hand_pack.cpp
  LIBS hf_runtime_export hf_predict hfrt CLI11::CLI11)
