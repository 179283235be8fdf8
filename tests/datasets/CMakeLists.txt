handforge_test(hf_datasets_tests
  SOURCES test_camera.cpp test_physical_limits.cpp test_depth_image.cpp test_joint_layouts.cpp test_hdf5_file.cpp test_dataset_pack.cpp test_run_length_deflate.cpp
          loader_fixtures.cpp test_label_parsers.cpp test_community_format.cpp test_mat_and_png.cpp test_mat_file_check.cpp test_loaders.cpp test_pack_conversion.cpp test_core_guards.cpp
  LIBS hf_datasets hf_loaders hf_pcl PkgConfig::TOMLPP PkgConfig::LIBDEFLATE ZLIB::ZLIB)

# hf-data's error path: bad input gives one line on stderr naming the culprit and exit status 1.
add_test(NAME hf_data_bad_root_exits_nonzero
         COMMAND sh -c "out=$($<TARGET_FILE:hf-data> check --dataset cvar --root /nonexistent/cvar 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && [ \"$out\" = 'hf-data: error: /nonexistent/cvar: CVAR root is not a directory' ]")
add_test(NAME hf_data_bad_pack_exits_nonzero
         COMMAND sh -c "out=$($<TARGET_FILE:hf-data> info /nonexistent/pack.h5 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && echo \"$out\" | grep -q '^hf-data: error: /nonexistent/pack.h5'")
