handforge_test(hf_hso_tests
  SOURCES test_silver_energy.cpp test_quaternion_average.cpp test_hso_model.cpp synthetic_hands.cpp
  LIBS hf_hso hf_labeling)
# The golden energy renders (eval/predict/hso_golden_energy.hpp): its test links the prediction layer.
handforge_test(hf_hso_golden_tests
  SOURCES test_hso_golden_energy.cpp synthetic_hands.cpp
  LIBS hf_predict hf_labeling)

# hf-label synth -> hf-train hso -> hf-predict -> hf-eval on a few synthetic frames.
add_test(NAME hso.predict_eval
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hso_predict_eval.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/train/configs/synth_demo.toml)
set_tests_properties(hso.predict_eval PROPERTIES TIMEOUT 300)
