cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5 needs it to probe the C library.
project(handforge VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Offline toolchain for depth-based 3D hand pose estimation")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(HANDFORGE_ASSET_DIR "$ENV{HOME}/.cache/handforge/assets/webxr-input-profiles-assets-1.0.20"
    CACHE PATH "Folder holding generic-hand/{left,right}.glb (filled by scripts/setup)")
option(HANDFORGE_WERROR "Treat warnings in handforge's own targets as errors" ON)
option(HANDFORGE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test --sanitize)" OFF)
set(HANDFORGE_SANITIZE_COMPILE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
set(HANDFORGE_SANITIZE_LINK_FLAGS -fsanitize=address,undefined)
if(HANDFORGE_SANITIZE)
  add_compile_options(${HANDFORGE_SANITIZE_COMPILE_FLAGS})
  add_link_options(${HANDFORGE_SANITIZE_LINK_FLAGS})
  set(HANDFORGE_SANITIZE_BOOL TRUE)
  # The installed pkg-config file carries them too (cmake/handforge-datasets.pc.in).
  list(JOIN HANDFORGE_SANITIZE_COMPILE_FLAGS " " HF_PC_SANITIZE_CFLAGS)
  list(JOIN HANDFORGE_SANITIZE_LINK_FLAGS " " HF_PC_SANITIZE_LIBS)
else()
  set(HANDFORGE_SANITIZE_BOOL FALSE)
  set(HF_PC_SANITIZE_CFLAGS "")
  set(HF_PC_SANITIZE_LIBS "")
endif()

# ---- the seven chosen dependencies, all from Debian's packages -------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search features segmentation filters)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PNG REQUIRED)  # depth and label PNGs read with our own libpng error handlers (datasets/image_io.cpp)
find_package(ZLIB REQUIRED)  # MAT files' compressed elements (datasets/mat_file_bytes.cpp)
# ---- small well-kept libraries ------------------------------------------------------------------
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# Data-parallel forest training (`mpirun -np N hf-train rdf`, train/mpi_rank_group.cpp): Open MPI
# from Debian when found; without it hf-train trains in one process only.
find_package(MPI COMPONENTS CXX)
include(CMakeDependentOption)
cmake_dependent_option(HANDFORGE_MPI "Build data-parallel forest training on MPI" ON "MPI_CXX_FOUND" OFF)
# hf-train bench's peer, XGBoost's C API (Debian libxgboost-dev; its CMake package names a
# /usr/bin/xgboost that only the separate CLI package installs, so pkg-config finds it).
pkg_check_modules(XGBOOST REQUIRED IMPORTED_TARGET xgboost>=1.7)
# Packs deflate and inflate their frame chunks in worker threads (datasets/dataset_pack.cpp).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# HDF5's FindHDF5 gives variables; wrap them in one imported target.
add_library(hf_hdf5 INTERFACE)
target_include_directories(hf_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(hf_hdf5 INTERFACE ${HDF5_LIBRARIES} ${HDF5_CXX_LIBRARIES})
target_compile_definitions(hf_hdf5 INTERFACE ${HDF5_DEFINITIONS})

# PCL's variables likewise; only the few .cpp files that need PCL include its headers.
add_library(hf_pcl INTERFACE)
target_include_directories(hf_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
# Only the components handforge uses, not the visualisation stack PCL_LIBRARIES drags in.
target_link_libraries(hf_pcl INTERFACE ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
                      ${PCL_FEATURES_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
target_compile_definitions(hf_pcl INTERFACE ${PCL_DEFINITIONS})

# Warnings for our own targets only.
function(handforge_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(HANDFORGE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
endfunction()

# hf-<name> executables: thin wrappers, all landing in build/bin.
function(handforge_executable name)
  add_executable(${name} ${ARGN})
  handforge_target_options(${name})
  target_link_libraries(${name} PRIVATE hf_tool_cli)
endfunction()

enable_testing()
include(GoogleTest)

add_subdirectory(datasets)
add_subdirectory(models)
add_subdirectory(labeling)
add_subdirectory(train)
add_subdirectory(eval)
add_subdirectory(scripts)
add_subdirectory(tests)

include(cmake/handforge_install.cmake)
