# models/lrf/: the Latent Regression Forest (Tang et al. CVPR 2014, §4.2) on the forest engine: stages
# per latent tree vertex with division nodes, the staged training with the error regressor
# (Algorithm 1), the coarse-to-fine search (Algorithm 2) and the model file.
add_library(hf_lrf
  lrf_settings.cpp
  lrf_training_set.cpp
  lrf_forest.cpp
  division_graft.cpp
  lrf_trainer.cpp
  lrf_prediction.cpp
  lrf_file.cpp)
handforge_target_options(hf_lrf)
target_link_libraries(hf_lrf PUBLIC hf_pose_regression hf_latent_tree hf_forest hf_forest_engine hf_model_file hf_segmentation hf_datasets
                      Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE PkgConfig::TOMLPP)
