handforge_test(hf_cdo_tests
  SOURCES cdo_test_hand.cpp test_body_shape.cpp test_projected_gauss_seidel.cpp test_cdo_settings.cpp test_forced_failure.cpp
  LIBS hf_cdo)
