#pragma once
// Any FrameSource -> the HDF5 dataset pack (datasets/dataset_pack.hpp). Frames are decoded in
// parallel in batches (OpenMP over the frames of a batch) and appended in order, so memory stays
// bounded by one batch and the output does not depend on the thread count; the pack is written to a
// temporary name and renamed only when every frame is in (atomic).
#include "datasets/core/progress.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/frame.hpp"

#include <cstddef>
#include <filesystem>

namespace hf::datasets {

// Frames decoded at once: a batch of 4096 VGA frames with labels is about 4 GB, the most a batch may hold.
inline constexpr std::size_t kMaxBatchFrames = 4096;

struct PackConversionOptions {
  std::size_t batch_frames = 64;
  std::size_t limit = 0;     // convert only the first `limit` frames (0 = all)
  std::size_t cycle_to = 0;  // benchmarking: repeat the source's frames until this many are written (0 = off)
};

struct PackConversionReport {
  std::size_t frames_written = 0;
  std::size_t frames_with_parts = 0;
  double seconds = 0;  // wall time, reported only (never stored in the pack)
};

PackConversionReport convert_to_pack(const FrameSource& source, const std::filesystem::path& out, core::Provenance provenance,
                                     const PackConversionOptions& options = {}, core::Progress* progress = nullptr);

}  // namespace hf::datasets
