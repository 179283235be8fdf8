# models/cdo/: the CDO model-fitting tracker (Krejov, Gilbert, Bowden, FG 2015 and CVIU 2017): the
# hand's 16 rigid bodies fitted to the forest-labelled cloud by projected Gauss-Seidel over impulses.
add_library(hf_cdo
  mass_properties.cpp
  rigid_body.cpp
  body_shape.cpp
  segment_closest_points.cpp
  hand_bodies.cpp
  constraint_row.cpp
  point_constraints.cpp
  joint_constraints.cpp
  collision_constraints.cpp
  solver_settings.cpp
  projected_gauss_seidel.cpp
  cdo_settings.cpp
  labelled_cloud.cpp
  forced_failure.cpp
  cdo_tracker.cpp
  cdo_tracker_file.cpp)
handforge_target_options(hf_cdo)
target_link_libraries(hf_cdo PUBLIC hf_hand hf_forest hf_model_file hf_segmentation hf_datasets Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE hf_pcl PkgConfig::TOMLPP fmt::fmt)
