# models/retrieval/: the hierarchical nearest-neighbour pose retrieval of the NCTU thesis on depth: the
# normalised tiny query, chamfer distance, PCA, the kd-tree (FLANN, only in kd_tree.cpp), farthest-point
# sampling, the databases and their model file (kind retrieval-db), the four-stage search with its
# Levenberg–Marquardt refinement. Building a database renders, so the builder lives in train/.
add_library(hf_retrieval
  tiny_image.cpp
  chamfer.cpp
  pca.cpp
  kd_tree.cpp
  farthest_point_sampling.cpp
  retrieval_database.cpp
  retrieval_file.cpp
  levenberg_marquardt.cpp
  retrieval_search.cpp)
handforge_target_options(hf_retrieval)
# FLANN's headers call LZ4 (its index serialisation), which the linker needs named.
target_link_libraries(hf_retrieval PUBLIC hf_pose_regression hf_segmentation hf_model_file hf_hand hf_datasets Eigen3::Eigen
                      OpenMP::OpenMP_CXX PRIVATE opencv_core opencv_imgproc hf_pcl lz4 fmt::fmt)
