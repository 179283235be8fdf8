handforge_test(hf_labeling_tests
  SOURCES test_renderer.cpp test_labeling.cpp test_synthesis.cpp
  LIBS hf_labeling)
