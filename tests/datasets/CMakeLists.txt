handforge_test(hf_datasets_tests
  SOURCES test_camera.cpp test_depth_image.cpp test_joint_layouts.cpp test_hdf5_file.cpp test_dataset_pack.cpp
  LIBS hf_datasets hf_pcl)
