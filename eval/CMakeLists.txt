# eval/: scoring. Metrics, success curves, plots and reports over predictions and ground truth
# (hf-eval), the per-pixel confusion matrix, and the AR estimator's fingertip evaluation. The `bench`
# subcommand (bench/) is compiled into hf-eval only. eval/predict/ holds the prediction stage.
add_library(hf_eval
  frame_range.cpp
  thresholds.cpp
  joint_errors.cpp
  percentile.cpp
  error_statistics.cpp
  distribution.cpp
  success_curve.cpp
  hungarian_assignment.cpp
  fingertip_accuracy.cpp
  fingertip_visibility.cpp
  method_evaluation.cpp
  prediction_file.cpp
  method_spec.cpp
  eval_config.cpp
  eval_run.cpp
  eval_summary.cpp
  evaluation_csv.cpp
  base64.cpp
  gnuplot_plots.cpp
  html_report.cpp
  eval_outputs.cpp
  worst_frames.cpp
  frame_overlay.cpp
  worst_frame_figures.cpp
  confusion_matrix.cpp)
handforge_target_options(hf_eval)
target_link_libraries(hf_eval
  PUBLIC hf_datasets hf_loaders Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE hf_hdf5 PkgConfig::TOMLPP opencv_core opencv_imgproc opencv_imgcodecs)

# Scores that run a model family's own code: the forest on scattered pixels, the AR estimator's
# fingertips per CVAR folder with the stage that lost each missed tip, and where annotated tips sit.
add_library(hf_eval_models
  pixel_scoring.cpp
  fingertip_evaluation.cpp
  tip_annotation_stats.cpp)
handforge_target_options(hf_eval_models)
target_link_libraries(hf_eval_models PUBLIC hf_eval hf_forest hf_fingertip)

handforge_executable(hf-eval hf_eval_main.cpp fingertip_commands.cpp bench/eval_bench.cpp)
target_compile_definitions(hf-eval PRIVATE HANDFORGE_DEFAULT_CVAR_ROOT="${PROJECT_SOURCE_DIR}/../shared/data/cvar")
target_link_libraries(hf-eval PRIVATE hf_eval_models hf_loaders CLI11::CLI11)

add_subdirectory(predict)
