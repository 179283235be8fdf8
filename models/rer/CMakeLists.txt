# models/rer/: the Residual Error Regressor (Krejov, Gilbert, Bowden, CVIU 2017, §6): a cascade of
# PCA + ridge tiers on depth features around the CDO tracker's joints, trained by perturbing the tracker.
add_library(hf_rer
  rer_settings.cpp
  depth_features.cpp
  block_products.cpp
  pca.cpp
  ridge_regression.cpp
  cascade.cpp
  state_perturbation.cpp
  perturbed_samples.cpp
  frame_feature_reader.cpp
  file_fingerprint.cpp
  rer_model.cpp
  rer_model_file.cpp
  rer_with_tracker.cpp)
handforge_target_options(hf_rer)
target_link_libraries(hf_rer PUBLIC hf_cdo hf_hand hf_model_file hf_datasets Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::TOMLPP fmt::fmt)
