#pragma once
// Decoding a benchmark's depth PNG into a DepthImage: how raw values become millimetres and which
// raw values mean "no reading" are settings of each dataset, gathered here.
#include "datasets/depth_image.hpp"

#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

namespace hf::datasets {

enum class DepthPacking {
  kGray16,     // single-channel 16-bit PNG (ICVL, CVAR, Dexter1, MSHD)
  kNyuRgb,     // 8-bit RGB PNG, raw = (G << 8) | B (NYU)
};

struct DepthEncoding {
  DepthPacking packing = DepthPacking::kGray16;
  double scale_mm = 1.0;                     // depth_mm = raw * scale_mm (MSHD FingerPaint: 0.1)
  std::vector<std::uint16_t> invalid_raw;    // sentinels meaning no reading (0 is always invalid)
  double max_valid_mm = std::numeric_limits<double>::infinity();  // depths at or beyond are background
  int width_px = 0, height_px = 0;           // expected size (0 = any)
  // Images exactly one column wider than expected (CVAR P1, P3: an all-zero 321st column) are cropped;
  // any other size is an error.
  bool crop_extra_columns = false;
};

DepthImage read_depth_png(const std::filesystem::path& path, const DepthEncoding& encoding);

}  // namespace hf::datasets
