handforge_test(hf_eval_tests
  SOURCES test_metrics.cpp test_method_spec.cpp test_fingertips.cpp test_prediction_file.cpp
          test_method_evaluation.cpp test_eval_run.cpp test_published_icvl.cpp test_confusion_matrix.cpp test_cvar_fingertips.cpp
          test_predictor_registry.cpp test_prediction_run.cpp test_worst_frames.cpp predict_fixtures.cpp ../models/forest/toy_hand_pack.cpp
  LIBS hf_eval hf_eval_models hf_predict hf_loaders hf_hdf5 CLI11::CLI11)

add_test(NAME eval.fingertips_predict_eval
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fingertips_predict_eval.sh ${CMAKE_BINARY_DIR}/bin ${HANDFORGE_SHARED_DATA})
set_tests_properties(eval.fingertips_predict_eval PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
