handforge_test(hf_rer_tests
  SOURCES rer_test_frames.cpp test_cascade.cpp test_pca.cpp test_rer_model_file.cpp test_rer_features.cpp
  LIBS hf_rer OpenMP::OpenMP_CXX fmt::fmt)
