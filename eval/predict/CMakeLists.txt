# eval/predict/: the prediction stage between training and evaluation: one Predictor per model
# family, chosen by the model file's kind, run over any dataset by hf-predict into the HDF5
# predictions hf-eval scores. `hf-predict bench` (bench/) is compiled into the executable only.
# An OBJECT library: each family's *_predictor.cpp registers itself from a static initialiser that
# nothing refers to, which a static archive would let the linker drop (predictor_registry.hpp).
add_library(hf_predict OBJECT
  predictor_registry.cpp
  prediction_input.cpp
  prediction_summary.cpp
  prediction_run.cpp
  hand_part_forest_predictor.cpp
  fingertip_predictor.cpp
  holistic_forest_predictor.cpp
  patch_forest_predictor.cpp
  lrf_predictor.cpp
  cdo_predictor.cpp
  retrieval_predictor.cpp
  rer_predictor.cpp
  hso_golden_energy.cpp
  hso_predictor.cpp)
handforge_target_options(hf_predict)
target_link_libraries(hf_predict PUBLIC hf_forest hf_pose_regression hf_lrf hf_cdo hf_retrieval hf_rer hf_hso hf_labeling hf_fingertip hf_model_file hf_eval hf_loaders hf_datasets
  PRIVATE CLI11::CLI11)

handforge_executable(hf-predict hf_predict_main.cpp bench/fingertip_speed_bench.cpp bench/cdo_bench.cpp bench/rer_bench.cpp bench/retrieval_bench.cpp)
target_link_libraries(hf-predict PRIVATE hf_predict hf_fingertip_scenes CLI11::CLI11)
