# datasets/: the vocabulary every other folder speaks (cameras, depth images, joint layouts, hand
# parts, frames), the dataset pack, and the loaders that read each benchmark on its own layout.

add_subdirectory(core)

add_library(hf_datasets
  camera.cpp
  physical_limits.cpp
  depth_image.cpp
  depth_cloud.cpp
  joint_layout.cpp
  benchmark_layouts.cpp
  hand_parts.cpp
  camera_hdf5.cpp
  dataset_pack.cpp
  run_length_deflate.cpp
  pack_list.cpp
  pose_set.cpp
  hdf5_signature.cpp)
handforge_target_options(hf_datasets)
target_link_libraries(hf_datasets
  PUBLIC hf_core Eigen3::Eigen hf_hdf5 nlohmann_json::nlohmann_json fmt::fmt OpenMP::OpenMP_CXX
  PRIVATE hf_pcl PkgConfig::LIBDEFLATE)

# The benchmark loaders (each dataset read on its own layout), their text and MAT label parsers, the
# community-format label and prediction text, PNG decoding, the open_dataset() registry and the
# ground truth read through it. Separate from hf_datasets so that OpenCV's codecs and matio are
# linked only by what reads datasets.
add_library(hf_loaders
  label_text.cpp
  icvl_labels.cpp
  cvar_labels.cpp
  dexter1_labels.cpp
  mat_file.cpp
  mat_file_bytes.cpp
  mat_file_check.cpp
  nyu_labels.cpp
  community_format.cpp
  image_io.cpp
  depth_png.cpp
  uvd_joints.cpp
  icvl_loader.cpp
  nyu_loader.cpp
  cvar_loader.cpp
  dexter1_loader.cpp
  image_sequence_loader.cpp
  dataset_registry.cpp
  ground_truth.cpp
  dataset_config.cpp
  pack_conversion.cpp
  dataset_check.cpp
  depth_statistics.cpp)
handforge_target_options(hf_loaders)
target_link_libraries(hf_loaders PUBLIC hf_datasets PRIVATE opencv_core opencv_imgcodecs PNG::PNG PkgConfig::MATIO PkgConfig::TOMLPP ZLIB::ZLIB)

handforge_executable(hf-data hf_data_main.cpp)
target_link_libraries(hf-data PRIVATE hf_loaders CLI11::CLI11)
