# A project of a handforge user: find the installed package, link one library, read a pack.
cmake_minimum_required(VERSION 3.25)
project(handforge_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(handforge 0.1 REQUIRED)
add_executable(pack_summary pack_summary.cpp)
target_link_libraries(pack_summary PRIVATE handforge::hf_datasets)
