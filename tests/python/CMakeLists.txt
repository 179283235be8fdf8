# tests/python/: the h5py examples of python/ agree with the tools bit for bit (issue 22).
add_test(NAME python.walk_forest_matches_hf_predict
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_examples.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/python)
set_tests_properties(python.walk_forest_matches_hf_predict PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
