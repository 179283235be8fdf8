# labeling/fingertip_scenes/: analytic synthetic depth scenes for the AR-glasses estimator: a
# capsule-and-ellipsoid hand with its forearm from the bottom edge, distractors, and the paper's three
# benchmark configurations (hand, + clutter, + clutter and a plane).
add_library(hf_fingertip_scenes synthetic_scene.cpp synthetic_hand.cpp)
handforge_target_options(hf_fingertip_scenes)
target_link_libraries(hf_fingertip_scenes PUBLIC hf_datasets Eigen3::Eigen PRIVATE fmt::fmt)
