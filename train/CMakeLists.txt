# train/: hf-train (one subcommand per model family) and its default configurations.
add_library(hf_train
  rdf_training_run.cpp
  rdf_benchmark.cpp)
handforge_target_options(hf_train)
target_link_libraries(hf_train PUBLIC hf_forest hf_eval PRIVATE opencv_core opencv_ml)

handforge_executable(hf-train hf_train_main.cpp)
target_link_libraries(hf-train PRIVATE hf_train hf_fingertip CLI11::CLI11)
