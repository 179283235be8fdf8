// libFuzzer target: the runtime reader (models/runtime/handforge_runtime.hpp) must turn any bytes
// into a model or one hfrt::Error, and a model it loads must label a small frame without fault.
#include "models/runtime/handforge_runtime.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hfrt::Model model = hfrt::Model::from_memory(data, size);
    // A 24 x 16 frame: a slanted block in front of an empty background.
    std::vector<std::uint16_t> depth(24 * 16, 0);
    for (int v = 3; v < 13; ++v)
      for (int u = 4; u < 20; ++u) depth[static_cast<std::size_t>(v) * 24 + u] = static_cast<std::uint16_t>(450 + 4 * u);
    const double centre[3] = {0, 0, 500};
    (void)model.label(depth.data(), 24, 16, {30.0, 31.0, 12.0, 8.0, false}, centre);
  } catch (const hfrt::Error&) {
  }
  return 0;
}
