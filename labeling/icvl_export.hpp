#pragma once
// Writes frames in ICVL's on-disk format, so that the ICVL loader path is exercised end to end on
// data whose truth is known:
//   <root>/Training/Depth/<sequence>/image_NNNN.png   16-bit PNG, depth in mm, no reading = 32001
//   <root>/Training/labels.txt                        "<sequence>/image_NNNN.png u1 v1 d1 ... u16 v16 d16"
// Joints are mapped to ICVL's 16 (datasets/benchmark_layouts.hpp) and projected with the frame's
// camera. The tree is written under `<root>.tmp` and renamed over `root` when complete.
#include "datasets/core/progress.hpp"
#include "datasets/frame.hpp"

#include <filesystem>
#include <string>

namespace hf::labeling {

struct IcvlExportSettings {
  std::string sequence = "synth";
  std::uint16_t invalid_raw = 32001;  // ICVL's no-reading value
};

// Returns the number of frames written. Throws hf::core::Error naming the file on failure.
std::size_t write_icvl_dataset(const datasets::FrameSource& source, const std::filesystem::path& root,
                               const IcvlExportSettings& settings = {}, core::Progress* progress = nullptr);

}  // namespace hf::labeling
