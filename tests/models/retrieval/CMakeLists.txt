handforge_test(hf_retrieval_tests
  SOURCES test_chamfer.cpp test_retrieval_search.cpp test_retrieval_file.cpp toy_database.cpp
  LIBS hf_retrieval)
# The builder renders, so it sits in train/; its determinism test links it.
handforge_test(hf_retrieval_build_tests SOURCES test_retrieval_build.cpp LIBS hf_train)

# hf-train retrieval -> hf-predict (each stage) -> hf-eval on a few synthetic frames.
add_test(NAME retrieval.predict_eval
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/retrieval_predict_eval.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/train/configs/synth_demo.toml)
set_tests_properties(retrieval.predict_eval PROPERTIES TIMEOUT 300)
