handforge_test(hf_eval_tests
  SOURCES test_metrics.cpp test_community_format.cpp test_fingertips.cpp test_prediction_file.cpp
          test_method_evaluation.cpp test_eval_run.cpp test_published_icvl.cpp
  LIBS hf_eval hf_hdf5)
