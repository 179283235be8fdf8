// libFuzzer target: every CVAR annotation parser must turn any bytes into records or one hf::core::Error.
#include "datasets/cvar_labels.hpp"

#include "datasets/core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {
template <typename F>
void guarded(F&& f) {
  try {
    f();
  } catch (const hf::core::Error&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  guarded([&] { hf::datasets::parse_cvar_joints(text, "joint.txt", "P1"); });
  guarded([&] { hf::datasets::parse_cvar_visibility(text, "vis.txt", "P1"); });
  guarded([&] { hf::datasets::parse_cvar_zorder(text, "pb.txt", "P1"); });
  guarded([&] { hf::datasets::parse_cvar_subset(text, "subset_files.txt", "P1"); });
  guarded([&] { hf::datasets::parse_cvar_fingertip_visibility(text, "visible_fingertips.txt", ""); });
  return 0;
}
