#include "models/fingertip/wrist_points.hpp"

namespace hf::fingertip {

WristPoints find_wrist_points(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm,
                              const WristSettings& settings, int height_px) {
  WristPoints w;
  const int n = contour.size();
  if (n < 3) return w;
  auto on_base = [&](int i) {
    const cv::Point& p = contour.pixel(i);
    return p.y >= height_px - 1 - settings.bottom_margin_px || blob.base.at<std::uint8_t>(p.y, p.x) != 0;
  };
  // The longest run of consecutive base points; its two ends are where the walk starts.
  int best_start = -1, best_len = 0;
  int first_off = -1;
  for (int i = 0; i < n; ++i)
    if (!on_base(i)) {
      first_off = i;
      break;
    }
  int start_a = -1, start_b = -1;
  if (first_off >= 0) {
    for (int k = 0; k < n;) {
      const int i = contour.wrap(first_off + k);
      if (!on_base(i)) {
        ++k;
        continue;
      }
      int len = 0;
      while (len < n && on_base(contour.wrap(i + len))) ++len;
      if (len > best_len) {
        best_len = len;
        best_start = i;
      }
      k += len;
    }
  }
  if (best_start >= 0) {
    start_a = contour.wrap(best_start - 1);         // just before the run
    start_b = contour.wrap(best_start + best_len);  // just after it
  } else {
    int lowest = 0;
    for (int i = 1; i < n; ++i)
      if (contour.pixel(i).y > contour.pixel(lowest).y) lowest = i;
    start_a = start_b = lowest;
  }
  const float limit = static_cast<float>(settings.wrist_distance_mm);
  auto walk = [&](int i, int step) {
    for (int k = 0; k < n / 2; ++k, i = contour.wrap(i + step))
      if ((contour.xyz_mm(i) - palm.center_mm).norm() <= limit) return i;
    return i;
  };
  w.contour_index = {walk(start_a, -1), walk(start_b, +1)};
  w.found = true;
  return w;
}

}  // namespace hf::fingertip
