# labeling/: Embree ray casting (the only code that names Embree is ray_scene.{hpp,cpp}), the hand
# renderer, the ray-cast and nearest-bone part labellers, the pose sampler, the depth noise model,
# scene geometry, synthetic dataset generation, ICVL export, overlays; and hf-label, whose `bench`
# subcommand (bench/) is compiled into the executable only.
add_library(hf_labeling
  ray_scene.cpp
  hand_renderer.cpp
  hand_placement.cpp
  overlay.cpp
  hand_gestures.cpp
  pose_sampler.cpp
  pose_sequence.cpp
  depth_noise.cpp
  scene_geometry.cpp
  bone_segments.cpp
  part_labeler.cpp
  nearest_bone_labeler.cpp
  pose_params.cpp
  synthetic_frames.cpp
  icvl_export.cpp
  relabel.cpp
  synth_config.cpp)
handforge_target_options(hf_labeling)
target_link_libraries(hf_labeling
  PUBLIC hf_hand hf_datasets hf_loaders Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE embree PkgConfig::TOMLPP opencv_core opencv_imgproc opencv_imgcodecs)
handforge_executable(hf-label hf_label_main.cpp bench/label_bench.cpp)
target_link_libraries(hf-label PRIVATE hf_labeling CLI11::CLI11)
# The benchmark's default CVAR location (beside the checkout); absent data is skipped.
target_compile_definitions(hf-label PRIVATE HANDFORGE_DEFAULT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

add_subdirectory(fingertip_scenes)
