#include "datasets/depth_statistics.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace hf::datasets {

DepthStatistics depth_statistics(const FrameSource& source, std::size_t stride) {
  stride = std::max<std::size_t>(1, stride);
  const std::size_t n = (source.size() + stride - 1) / stride;
  struct Partial {
    std::size_t pixels = 0, valid = 0;
    double sum = 0, lo = std::numeric_limits<double>::max(), hi = 0;
    std::string error;
  };
  std::vector<Partial> parts(n);
#pragma omp parallel for schedule(dynamic, 8)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(n); ++k) {
    Partial& p = parts[k];
    Frame f;
    try {
      f = source.load(static_cast<std::size_t>(k) * stride);
    } catch (const std::exception& e) {
      p.error = e.what();
      continue;
    }
    p.pixels = f.depth.size();
    const auto depth = f.depth.depth_mm();
    const auto valid = f.depth.valid_mask();
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (!valid[i]) continue;
      ++p.valid;
      p.sum += depth[i];
      p.lo = std::min<double>(p.lo, depth[i]);
      p.hi = std::max<double>(p.hi, depth[i]);
    }
  }
  DepthStatistics s;
  s.frames_sampled = n;
  double sum = 0, lo = std::numeric_limits<double>::max(), hi = 0;
  for (const Partial& p : parts) {
    if (!p.error.empty()) throw core::Error(p.error);
    s.pixels += p.pixels;
    s.valid_pixels += p.valid;
    sum += p.sum;
    lo = std::min(lo, p.lo);
    hi = std::max(hi, p.hi);
  }
  if (s.valid_pixels > 0) {
    s.min_depth_mm = lo;
    s.max_depth_mm = hi;
    s.mean_depth_mm = sum / static_cast<double>(s.valid_pixels);
  }
  return s;
}

}  // namespace hf::datasets
