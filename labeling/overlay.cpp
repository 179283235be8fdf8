#include "labeling/overlay.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/hand_parts.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hf::labeling {

std::string encode_overlay_png(const datasets::Frame& f, const OverlaySettings& s) {
  const int w = f.depth.width(), h = f.depth.height();
  if (w <= 0 || h <= 0) throw core::Error(fmt::format("overlay of frame '{}': empty depth image", f.id));
  // Grey range over the depths near the hand: the 2nd..98th percentile of valid depths, so that a far
  // wall does not flatten the hand.
  std::vector<float> valid;
  valid.reserve(f.depth.valid_count());
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (f.depth.valid(u, v)) valid.push_back(f.depth.depth_mm(u, v));
  float lo = 0, hi = 1;
  if (!valid.empty()) {
    std::sort(valid.begin(), valid.end());
    lo = valid[valid.size() * 2 / 100];
    hi = std::max(lo + 1.0f, valid[valid.size() * 98 / 100]);
  }
  cv::Mat img(h, w, CV_8UC3);
  const bool parts = s.draw_parts && f.parts && f.parts->labels.size() == f.depth.size();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      double g = 0;
      if (f.depth.valid(u, v)) g = 40.0 + 215.0 * std::clamp((hi - f.depth.depth_mm(u, v)) / (hi - lo), 0.0f, 1.0f);
      double rgb[3] = {g, g, g};
      if (parts) {
        const std::uint8_t l = f.parts->at(u, v);
        if (l != datasets::kBackgroundLabel) {
          const auto c = datasets::part_colour(l);
          for (int k = 0; k < 3; ++k) rgb[k] = (1 - s.part_opacity) * g + s.part_opacity * c[k];
        }
      }
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<std::uint8_t>(rgb[2]), static_cast<std::uint8_t>(rgb[1]),
                                          static_cast<std::uint8_t>(rgb[0]));
    }
  const int k = std::max(1, s.upscale);
  cv::Mat big;
  cv::resize(img, big, cv::Size(w * k, h * k), 0, 0, cv::INTER_NEAREST);
  if (s.draw_joints && f.layout && f.joints.size() == f.layout->size()) {
    auto at = [&](int j) {
      const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(Eigen::Vector3d(f.joints.xyz_mm.col(j)));
      return cv::Point(static_cast<int>((uvd.x() + 0.5) * k), static_cast<int>((uvd.y() + 0.5) * k));
    };
    for (int j = 0; j < f.joints.size(); ++j) {
      const int p = f.layout->parent(j);
      if (p >= 0 && f.joints.valid[j] && f.joints.valid[p])
        cv::line(big, at(p), at(j), cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    for (int j = 0; j < f.joints.size(); ++j)
      if (f.joints.valid[j] && f.joints.xyz_mm(2, j) > 0) {
        cv::circle(big, at(j), 2 + k / 2, cv::Scalar(0, 0, 0), -1, cv::LINE_AA);
        cv::circle(big, at(j), 1 + k / 2, cv::Scalar(40, 230, 255), -1, cv::LINE_AA);
      }
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", big, bytes)) throw core::Error(fmt::format("overlay of frame '{}': PNG encoding failed", f.id));
  return {bytes.begin(), bytes.end()};
}

void write_overlay_png(const datasets::Frame& f, const std::filesystem::path& path, const OverlaySettings& s) {
  core::write_file_atomically(path, encode_overlay_png(f, s));
}

}  // namespace hf::labeling
