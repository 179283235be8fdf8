# hf-train end to end: data-parallel training under mpirun (when built with MPI) and checkpoints.
handforge_test(hf_train_tests
  SOURCES test_rdf_ranks_and_checkpoints.cpp test_shipped_configs.cpp ../models/forest/toy_hand_pack.cpp
  LIBS hf_train hf_forest hf_datasets)
target_compile_definitions(hf_train_tests PRIVATE HF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hf_train_tests hf-train)
if(HANDFORGE_MPI)
  target_compile_definitions(hf_train_tests PRIVATE HF_MPI_BUILT=1 HF_MPIEXEC="${MPIEXEC_EXECUTABLE}")
else()
  target_compile_definitions(hf_train_tests PRIVATE HF_MPI_BUILT=0 HF_MPIEXEC="")
endif()
target_compile_definitions(hf_train_tests PRIVATE HF_TRAIN_EXE="$<TARGET_FILE:hf-train>")
# bench_peers runs `hf-train bench` with its XGBoost peer on the
# hostile fixtures' 4-frame pack and checks the table and the JSON it writes.
add_test(NAME train.bench_peers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_peers.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests/hostile/fixtures)
set_tests_properties(train.bench_peers PROPERTIES FIXTURES_REQUIRED hostile TIMEOUT 300)
