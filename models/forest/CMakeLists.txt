# models/forest/: the decision forest engine (interfaces, level-wise trainer, compact tree tables)
# and its first client, the per-pixel hand-part classifier (depth-difference features, class
# histograms, information gain, model file, inference, mean-shift joint proposals).
add_library(hf_forest
  depth_difference_feature.cpp
  depth_probe_block.cpp
  lockstep_tree_walk.cpp
  threshold_bins.cpp
  cpu_features.cpp
  probe_image.cpp
  hand_segmentation.cpp
  information_gain.cpp
  pixel_training_set.cpp
  rdf_settings.cpp
  hand_part_training_context.cpp
  hand_part_forest.cpp
  hand_part_forest_trainer.cpp
  hand_part_forest_file.cpp
  part_joint_regressor.cpp
  frame_labelling.cpp
  posterior_filter.cpp
  part_mean_shift.cpp
  confusion_matrix.cpp)
handforge_target_options(hf_forest)
# The vector probes must round each product as the scalar reference does: no contraction into FMA.
set_source_files_properties(depth_probe_block.cpp lockstep_tree_walk.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(hf_forest PUBLIC hf_model_file hf_hand hf_datasets Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE PkgConfig::TOMLPP)
