# models/runtime/: the runtime format (docs/runtime_format.md). The reader (handforge_runtime.hpp,
# the C API handforge_runtime.h over it in handforge_runtime_c.cpp) is C++17 with the standard
# library only and is built here as hfrt, a target that links nothing and sees no handforge include
# folder (so a handforge include in the reader fails the build); the writer (export/) is a models-
# layer library; hf-export is its command; examples/ reads a depth PNG with the reader alone.
add_library(hfrt STATIC handforge_runtime_c.cpp)
set_target_properties(hfrt PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(hfrt PRIVATE -Wall -Wextra -Werror -pedantic)
target_include_directories(hfrt INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
get_target_property(hfrt_links hfrt LINK_LIBRARIES)
get_target_property(hfrt_interface_links hfrt INTERFACE_LINK_LIBRARIES)
if(hfrt_links OR hfrt_interface_links)
  message(FATAL_ERROR "hfrt, the runtime reader, must link nothing but the C++ standard library (links: ${hfrt_links} ${hfrt_interface_links})")
endif()

add_library(hf_runtime_export
  export/runtime_file.cpp
  export/model_file_camera.cpp
  export/hand_part_forest_export.cpp)
handforge_target_options(hf_runtime_export)
target_link_libraries(hf_runtime_export PUBLIC hf_forest hf_model_file hf_datasets fmt::fmt)

handforge_executable(hf-export hf_export_main.cpp bench/runtime_bench.cpp)
target_link_libraries(hf-export PRIVATE hf_runtime_export hf_predict CLI11::CLI11)

add_subdirectory(examples)
