# The Latent Regression Forest: division semantics on hand-made trees, the model file's reader, a small
# train + predict on the regression forests' toy packs, and determinism on any thread count.
handforge_test(hf_lrf_tests
  SOURCES test_lrf_division.cpp test_lrf_file.cpp test_lrf_training.cpp tiny_lrf.cpp
          ${PROJECT_SOURCE_DIR}/tests/models/pose_regression/toy_pose_pack.cpp
          ${PROJECT_SOURCE_DIR}/tests/models/pose_regression/toy_forests.cpp
  LIBS hf_lrf hf_loaders)
target_include_directories(hf_lrf_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/models/pose_regression)

# hf-label synth -> hf-train ltm -> hf-train lrf -> hf-predict -> hf-eval on a few synthetic frames.
add_test(NAME lrf.predict_eval
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lrf_predict_eval.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/train/configs/synth_demo.toml)
set_tests_properties(lrf.predict_eval PROPERTIES TIMEOUT 300)
