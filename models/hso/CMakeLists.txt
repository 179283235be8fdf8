# models/hso/: Hierarchical Sampling Optimisation (Tang et al. ICCV 2015): the 12 partial poses, their
# training samples, forests with mixture leaves, the silver energy, the search (the golden energy is
# passed in: it renders, eval/predict/hso_golden_energy.hpp), the model file.
add_library(hf_hso
  partial_poses.cpp
  quaternion_average.cpp
  leaf_clusters.cpp
  hso_settings.cpp
  hso_training_set.cpp
  hso_trainer.cpp
  observed_frame.cpp
  silver_energy.cpp
  leaf_mixture.cpp
  hso_search.cpp
  hso_file.cpp)
handforge_target_options(hf_hso)
target_link_libraries(hf_hso PUBLIC hf_pose_regression hf_forest hf_forest_engine hf_hand hf_model_file hf_segmentation hf_datasets
                      Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE opencv_core opencv_imgproc)
