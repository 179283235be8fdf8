// libFuzzer target: the ICVL label parser must turn any bytes into labels or one hf::core::Error.
#include "datasets/core/error.hpp"

#include "datasets/icvl_labels.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool skip : {false, true}) {
    try {
      const hf::datasets::IcvlLabelFile f = hf::datasets::parse_icvl_labels(text, "fuzz.txt", skip);
      for (const hf::datasets::IcvlLabel& l : f.labels) (void)hf::datasets::icvl_is_rotated_copy(l.image_path);
    } catch (const hf::core::Error&) {
    }
  }
  return 0;
}
