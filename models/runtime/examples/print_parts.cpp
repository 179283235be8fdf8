// hfrt_print_parts MODEL.hfrt DEPTH.png FX FY CX CY [HAND_X HAND_Y HAND_Z]
// Labels a 16-bit depth PNG (millimetres, 0 = no reading) with a runtime model and prints how many
// pixels each part got and the 21 joints: everything a program needs is handforge_runtime.hpp and a
// PNG decoder (stb_image). The hand centre (mm, camera coordinates) is needed by models that
// segment the hand by radius.
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>

#include "handforge_runtime.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 7 && argc != 10) {
    std::fprintf(stderr, "usage: %s MODEL.hfrt DEPTH.png FX FY CX CY [HAND_X HAND_Y HAND_Z]\n", argv[0]);
    return 2;
  }
  int width = 0, height = 0, channels = 0;
  stbi_us* png = stbi_load_16(argv[2], &width, &height, &channels, 1);
  if (png == nullptr) {
    std::fprintf(stderr, "%s: cannot read a PNG (%s)\n", argv[2], stbi_failure_reason());
    return 1;
  }
  const std::vector<std::uint16_t> depth_mm(png, png + static_cast<std::size_t>(width) * height);
  stbi_image_free(png);
  try {
    const hfrt::Model model = hfrt::Model::from_file(argv[1]);
    const hfrt::Intrinsics camera{std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]), false};
    const double centre[3] = {argc == 10 ? std::atof(argv[7]) : 0, argc == 10 ? std::atof(argv[8]) : 0, argc == 10 ? std::atof(argv[9]) : 0};
    const hfrt::Labelling l = model.label(depth_mm.data(), width, height, camera, argc == 10 ? centre : nullptr);
    std::vector<std::size_t> count(static_cast<std::size_t>(l.class_count), 0);
    for (std::size_t i = 0; i < l.pixel.size(); ++i) ++count[l.labels[l.pixel[i]]];
    std::printf("%zu hand pixels of %d x %d\n", l.pixel.size(), width, height);
    for (int c = 0; c < l.class_count; ++c) std::printf("part %2d: %zu pixels\n", c, count[static_cast<std::size_t>(c)]);
    for (int j = 0; j < hfrt::kJointCount; ++j) {
      const hfrt::Joint& p = l.joints[static_cast<std::size_t>(j)];
      if (p.valid)
        std::printf("joint %2d: %9.2f %9.2f %9.2f mm\n", j, p.xyz_mm[0], p.xyz_mm[1], p.xyz_mm[2]);
      else
        std::printf("joint %2d: none\n", j);
    }
  } catch (const hfrt::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
