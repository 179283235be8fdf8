#include "datasets/depth_png.hpp"

#include "datasets/core/error.hpp"
#include "datasets/image_io.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hf::datasets {

DepthImage read_depth_png(const std::filesystem::path& path, const DepthEncoding& e) {
  RawImage16 raw = e.packing == DepthPacking::kNyuRgb ? read_png_nyu_depth(path) : read_png_gray16(path);
  if (e.crop_extra_columns && e.width_px > 0 && raw.width_px == e.width_px + 1 && raw.height_px == e.height_px) {
    std::vector<std::uint16_t> cropped(static_cast<std::size_t>(e.width_px) * raw.height_px);
    for (int v = 0; v < raw.height_px; ++v)
      std::copy_n(&raw.pixels[static_cast<std::size_t>(v) * raw.width_px], e.width_px,
                  &cropped[static_cast<std::size_t>(v) * e.width_px]);
    raw.pixels = std::move(cropped);
    raw.width_px = e.width_px;
  }
  if ((e.width_px > 0 && raw.width_px != e.width_px) || (e.height_px > 0 && raw.height_px != e.height_px))
    throw core::Error(fmt::format("{}: depth image is {}x{}, expected {}x{}", path.string(), raw.width_px, raw.height_px,
                            e.width_px, e.height_px));
  DepthImage depth = DepthImage::from_raw(raw.pixels, raw.width_px, raw.height_px, e.scale_mm, e.invalid_raw, true);
  if (e.max_valid_mm < std::numeric_limits<double>::infinity())
    for (int v = 0; v < depth.height(); ++v)
      for (int u = 0; u < depth.width(); ++u)
        if (depth.valid(u, v) && depth.depth_mm(u, v) >= e.max_valid_mm) depth.invalidate(u, v);
  return depth;
}

}  // namespace hf::datasets
