# models/segmentation/: which pixels of a depth frame are the hand, one component for every predictor.
add_library(hf_segmentation hand_region.cpp)
handforge_target_options(hf_segmentation)
target_link_libraries(hf_segmentation PUBLIC hf_datasets Eigen3::Eigen fmt::fmt)
