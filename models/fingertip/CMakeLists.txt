# models/fingertip/: the AR-glasses hand model estimator (planes, hand blobs, SVR false-positive
# rejection, wrist points, fingertips, tracking), its synthetic scenes and its CVAR evaluation.
add_library(hf_fingertip
  fingertip_settings.cpp
  pixel_cloud.cpp
  surface_normals.cpp
  surface_normals_pcl.cpp
  plane_removal.cpp
  hand_blobs.cpp
  contour_points.cpp
  palm_center.cpp
  blob_feature.cpp
  blob_classifier.cpp
  wrist_points.cpp
  fingertip_candidates.cpp
  tip_position.cpp
  tip_annotation_stats.cpp
  distribution.cpp
  fingertip_tracker.cpp
  hand_model.cpp
  hand_model_estimator.cpp
  synthetic_scene.cpp
  synthetic_hand.cpp
  fingertip_evaluation.cpp
  blob_training_set.cpp
  speed_benchmark.cpp
  svm_training.cpp)
handforge_target_options(hf_fingertip)
target_link_libraries(hf_fingertip
  PUBLIC hf_datasets hf_eval hf_model_file Eigen3::Eigen opencv_core opencv_imgproc opencv_ml nlohmann_json::nlohmann_json
  PRIVATE hf_pcl PkgConfig::TOMLPP fmt::fmt)

handforge_executable(hf-fingertips hf_fingertips_main.cpp)
target_compile_definitions(hf-fingertips PRIVATE HANDFORGE_DEFAULT_CVAR_ROOT="${PROJECT_SOURCE_DIR}/../shared/data/cvar")
target_link_libraries(hf-fingertips PRIVATE hf_fingertip hf_loaders hf_eval CLI11::CLI11 fmt::fmt)

