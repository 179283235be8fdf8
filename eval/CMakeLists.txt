# eval/: metrics, success curves, plots and reports over predictions and ground truth (hf-eval).
add_library(hf_eval
  frame_range.cpp
  community_format.cpp
  pose_set.cpp
  thresholds.cpp
  joint_errors.cpp
  error_statistics.cpp
  success_curve.cpp
  hungarian_assignment.cpp
  fingertip_accuracy.cpp
  fingertip_visibility.cpp
  method_evaluation.cpp)
handforge_target_options(hf_eval)
target_link_libraries(hf_eval PUBLIC hf_datasets Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
