# models/forest/engine/: the problem-independent forest engine: the training-context, statistics and
# termination concepts, the level-wise trainer, threshold bins, the node table, leaf tables, class
# histograms with their information gain, and regression statistics with their covariance-trace gain
# and mean/spread leaves. It knows nothing of depth images or hands.
add_library(hf_forest_engine
  information_gain.cpp
  threshold_bins.cpp
  cpu_features.cpp)
handforge_target_options(hf_forest_engine)
target_link_libraries(hf_forest_engine PUBLIC hf_core Eigen3::Eigen OpenMP::OpenMP_CXX)
