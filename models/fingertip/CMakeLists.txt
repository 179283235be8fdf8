# models/fingertip/: the AR-glasses hand model estimator (planes, hand blobs, SVR false-positive
# rejection, wrist points, fingertips, tracking) and its blob-classifier model file. Its training
# lives in train/, its synthetic scenes in labeling/fingertip_scenes/, its evaluation in eval/.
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
  hand_choice.cpp
  wrist_points.cpp
  fingertip_candidates.cpp
  tip_position.cpp
  fingertip_tracker.cpp
  hand_model.cpp
  hand_model_estimator.cpp)
handforge_target_options(hf_fingertip)
target_link_libraries(hf_fingertip
  PUBLIC hf_datasets hf_model_file Eigen3::Eigen opencv_core opencv_imgproc opencv_ml nlohmann_json::nlohmann_json
  PRIVATE hf_pcl PkgConfig::TOMLPP fmt::fmt)
