handforge_test(hf_datasets_tests
  SOURCES test_camera.cpp test_depth_image.cpp test_joint_layouts.cpp test_hdf5_file.cpp test_dataset_pack.cpp
          loader_fixtures.cpp test_label_parsers.cpp test_mat_and_png.cpp test_loaders.cpp
  LIBS hf_datasets hf_loaders hf_pcl)
