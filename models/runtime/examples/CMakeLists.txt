# The example reads 16-bit PNGs with stb_image (Debian's libstb-dev, installed by scripts/setup),
# and otherwise uses the runtime reader alone: C++17, no handforge include folder, no library.
find_path(HF_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
if(NOT HF_STB_INCLUDE_DIR)
  message(STATUS "stb_image.h not found (libstb-dev): hfrt_print_parts is not built")
  return()
endif()
add_executable(hfrt_print_parts print_parts.cpp)
set_target_properties(hfrt_print_parts PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(hfrt_print_parts PRIVATE -Wall -Wextra -Werror -pedantic)
target_include_directories(hfrt_print_parts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(hfrt_print_parts SYSTEM PRIVATE ${HF_STB_INCLUDE_DIR})
