handforge_test(hf_fingertip_tests
  SOURCES test_stages.cpp test_classifier_and_io.cpp test_tip_localisation.cpp test_keypoint_model.cpp test_hand_choice.cpp
  LIBS hf_fingertip hf_fingertip_scenes hf_train hf_eval_models hf_loaders)
