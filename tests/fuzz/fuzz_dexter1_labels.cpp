// libFuzzer target: the Dexter1 Pos3D / Pos2D parser must turn any bytes into markers or one hf::core::Error,
// and never let the missing-marker sentinel through as a coordinate.
#include "datasets/dexter1_labels.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (int vpm : {2, 3}) {
    try {
      const hf::datasets::Dexter1Markers m = hf::datasets::parse_dexter1_markers(text, "Pos3D.txt", vpm);
      for (const auto& frame : m.values)
        for (double v : frame)
          if (!(std::abs(v) < hf::datasets::kDexter1MissingThreshold)) std::abort();
    } catch (const hf::core::Error&) {
    }
  }
  return 0;
}
