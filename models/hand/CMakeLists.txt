# models/hand/: the rigged hand (assimp loader, pose, limits, kinematics, skinning, parts, forearm)
# and its capsule body model.
add_library(hf_hand
  hand_rig_loader.cpp
  forearm_mesh.cpp
  hand_pose.cpp
  joint_limits.cpp
  hand_kinematics.cpp
  capsule_body.cpp
  hand_ik.cpp)
handforge_target_options(hf_hand)
target_compile_definitions(hf_hand PRIVATE HANDFORGE_ASSET_DIR="${HANDFORGE_ASSET_DIR}")
target_link_libraries(hf_hand PUBLIC hf_datasets Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE assimp::assimp)

handforge_executable(hf-rig hf_rig_main.cpp)
target_link_libraries(hf-rig PRIVATE hf_hand CLI11::CLI11)
