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
  method_evaluation.cpp
  prediction_file.cpp
  benchmark_preset.cpp
  frame_source_registry.cpp
  ground_truth.cpp
  method_spec.cpp
  eval_config.cpp
  eval_run.cpp
  eval_summary.cpp
  evaluation_csv.cpp
  base64.cpp
  gnuplot_plots.cpp
  html_report.cpp
  eval_outputs.cpp
  eval_benchmark.cpp)
handforge_target_options(hf_eval)
target_link_libraries(hf_eval
  PUBLIC hf_datasets hf_loaders Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE hf_hdf5 PkgConfig::TOMLPP)

handforge_executable(hf-eval hf_eval_main.cpp)
target_link_libraries(hf-eval PRIVATE hf_eval CLI11::CLI11)

# hf-predict: runs any trained model over any dataset and writes the predictions hf-eval reads.
add_library(hf_predict rdf_prediction_run.cpp fingertip_prediction_run.cpp)
handforge_target_options(hf_predict)
target_link_libraries(hf_predict PUBLIC hf_forest hf_fingertip hf_eval hf_loaders hf_datasets)

handforge_executable(hf-predict hf_predict_main.cpp)
target_link_libraries(hf-predict PRIVATE hf_predict CLI11::CLI11)
