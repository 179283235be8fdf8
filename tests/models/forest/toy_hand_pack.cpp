#include "toy_hand_pack.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/random_stream.hpp"
#include "datasets/dataset_pack.hpp"

namespace hf::forest::testing {

void write_toy_hand_pack(const std::filesystem::path& path, int frames, std::uint64_t seed) {
  const datasets::Camera cam = datasets::icvl_camera();
  datasets::PackHeader h{cam, "icvl", {}, true, core::Provenance{"toy_hand_pack", "test", "test", seed, {{"frames", frames}}}};
  datasets::DatasetPackWriter w(path, h);
  core::RandomStream rng(seed);
  for (int i = 0; i < frames; ++i) {
    datasets::Frame f;
    f.id = "toy/" + std::to_string(i);
    f.sequence = "toy";
    f.camera = cam;
    f.depth = datasets::DepthImage(cam.width_px, cam.height_px);
    f.parts = datasets::PartLabelImage{cam.width_px, cam.height_px,
                             std::vector<std::uint8_t>(static_cast<std::size_t>(cam.width_px) * cam.height_px, 17)};
    f.layout = &datasets::benchmark_joints("icvl").layout;
    f.joints = datasets::JointPositions(16);
    const double depth_mm[3] = {420, 650, 900};
    for (int r = 0; r < 3; ++r) {
      const int w0 = 20 + static_cast<int>(rng.below(20)), h0 = 20 + static_cast<int>(rng.below(20));
      const int u0 = 10 + r * 100 + static_cast<int>(rng.below(40)), v0 = 20 + static_cast<int>(rng.below(150));
      const double d = depth_mm[r] + rng.uniform(-20, 20);
      for (int v = v0; v < v0 + h0; ++v)
        for (int u = u0; u < u0 + w0; ++u) {
          f.depth.set(u, v, static_cast<float>(d + 0.05 * (u - u0)));
          f.parts->labels[static_cast<std::size_t>(v) * cam.width_px + u] = kToyLabels[r];
        }
    }
    w.append(f);
  }
  w.commit();
}

}  // namespace hf::forest::testing
