# models/: one sub-folder per model family, and the model-file header they share.
add_library(hf_model_file model_file.cpp model_inspection.cpp)
handforge_target_options(hf_model_file)
target_link_libraries(hf_model_file PUBLIC hf_datasets)

add_subdirectory(hand)
add_subdirectory(forest)
add_subdirectory(fingertip)
add_subdirectory(segmentation)
add_subdirectory(pose_regression)
add_subdirectory(latent_tree)
add_subdirectory(lrf)
add_subdirectory(cdo)
add_subdirectory(runtime)
