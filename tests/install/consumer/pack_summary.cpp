// Prints a pack's frame count, camera and the depth at the first frame's centre pixel, through the
// installed headers and libraries only.
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: pack_summary PACK.h5\n");
    return 2;
  }
  try {
    const hf::datasets::DatasetPack pack(argv[1]);
    const hf::datasets::Camera camera = pack.camera();
    const hf::datasets::Frame frame = pack.load(0);
    std::printf("frames %zu camera %s fx %.2f width %d joints %zu\n", pack.size(), camera.name.c_str(), camera.fx_px,
                camera.width_px, frame.joints.size());
    return 0;
  } catch (const hf::core::Error& e) {
    std::fprintf(stderr, "pack_summary: %s\n", e.what());
    return 1;
  }
}
