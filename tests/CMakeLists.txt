# tests/: unit and integration tests mirroring the library folders.
add_executable(hf_tests
  datasets/test_camera.cpp
  datasets/test_depth_image.cpp
  datasets/test_joint_layouts.cpp
  datasets/test_hdf5_file.cpp
  models/hand/test_hand_rig.cpp
  models/hand/test_hand_kinematics.cpp)
handforge_target_options(hf_tests)
target_link_libraries(hf_tests PRIVATE hf_hand GTest::gtest_main hf_pcl)
target_compile_definitions(hf_tests PRIVATE HANDFORGE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(hf_tests DISCOVERY_TIMEOUT 60)
