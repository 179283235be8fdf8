# train/: hf-train (one subcommand per model family) and its default configurations: the hand-part
# forest (rdf) and the AR estimator's blob classifier (svm). The `bench` subcommand (bench/: our
# forest against OpenCV's RTrees and XGBoost hist) is compiled into the executable only.
# The shipped default configurations, compiled in (train/shipped_configs.hpp); reconfigures when they change.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/configs/rdf_default.toml" HF_RDF_DEFAULT_TOML)
if(HF_RDF_DEFAULT_TOML MATCHES "\\)hf_shipped_toml")
  message(FATAL_ERROR "train/configs/rdf_default.toml contains the raw-string delimiter )hf_shipped_toml")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/configs/rdf_default.toml")
configure_file(shipped_configs.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/shipped_configs.cpp" @ONLY)

add_library(hf_train
  "${CMAKE_CURRENT_BINARY_DIR}/shipped_configs.cpp"
  rdf_training_run.cpp
  rdf_checkpoint.cpp
  blob_training_set.cpp
  svm_training.cpp
  pose_regression_training_run.cpp
  ltm_training_run.cpp
  cdo_training.cpp
  retrieval_database_build.cpp
  rer_training.cpp)
handforge_target_options(hf_train)
target_link_libraries(hf_train PUBLIC hf_forest hf_pose_regression hf_latent_tree hf_lrf hf_cdo hf_rer hf_fingertip hf_fingertip_scenes hf_loaders
                      hf_retrieval hf_labeling)
# The ranks of `mpirun -np N hf-train rdf`: MPI when configured with it, else this process alone.
if(HANDFORGE_MPI)
  target_sources(hf_train PRIVATE mpi_rank_group.cpp)
  target_link_libraries(hf_train PRIVATE MPI::MPI_CXX)
  # The C API only: MPI's deprecated C++ bindings do not compile warning-free.
  target_compile_definitions(hf_train PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  target_sources(hf_train PRIVATE single_rank_group.cpp)
endif()

handforge_executable(hf-train hf_train_main.cpp commands/rdf_command.cpp commands/svm_command.cpp
                     commands/info_command.cpp commands/holistic_command.cpp commands/patch_command.cpp
                     commands/pose_regression_flags.cpp commands/ltm_command.cpp
                     commands/cdo_command.cpp commands/retrieval_command.cpp commands/rer_command.cpp commands/rer_compact_command.cpp commands/hso_command.cpp commands/lrf_command.cpp bench/bench_command.cpp bench/rdf_bench.cpp bench/xgboost_peer.cpp)
target_link_libraries(hf-train PRIVATE hf_train hf_hso hf_labeling hf_eval_models opencv_core opencv_ml PkgConfig::XGBOOST CLI11::CLI11)
