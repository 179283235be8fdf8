handforge_test(hf_eval_tests
  SOURCES test_published_icvl.cpp
  LIBS hf_eval)
