handforge_test(hf_labeling_tests
  SOURCES test_renderer.cpp test_labeling.cpp test_synthesis.cpp test_pose_sequence.cpp
  LIBS hf_labeling)
