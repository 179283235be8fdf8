#include "eval/frame_overlay.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace hf::eval {

namespace {
struct Skeleton {
  std::vector<cv::Point2d> uv;
  std::vector<bool> valid;
};

Skeleton project(const datasets::Camera& camera, const datasets::PoseSet& poses, std::size_t frame) {
  Skeleton s;
  for (int j = 0; j < poses.joint_count; ++j) {
    const Eigen::Vector3d p = poses.joint(frame, j);
    const bool ok = poses.is_valid(frame, j) && p.allFinite() && p.z() > 0;
    const Eigen::Vector3d uvd = ok ? camera.xyz_to_uvd(p) : Eigen::Vector3d::Zero();
    s.uv.emplace_back(uvd.x(), uvd.y());
    s.valid.push_back(ok);
  }
  return s;
}
}  // namespace

std::string encode_frame_overlay_png(const FrameOverlay& o) {
  const datasets::Camera& camera = *o.camera;
  const Skeleton gt = project(camera, *o.ground_truth, o.gt_frame);
  const Skeleton pred = project(camera, *o.prediction, o.pred_frame);

  // The crop: a square around both skeletons with a margin, inside the image where possible.
  double u0 = camera.width_px, v0 = camera.height_px, u1 = 0, v1 = 0, z_sum = 0;
  int z_n = 0;
  for (const Skeleton* s : {&gt, &pred})
    for (std::size_t j = 0; j < s->uv.size(); ++j)
      if (s->valid[j]) u0 = std::min(u0, s->uv[j].x), u1 = std::max(u1, s->uv[j].x), v0 = std::min(v0, s->uv[j].y), v1 = std::max(v1, s->uv[j].y);
  for (int j = 0; j < o.ground_truth->joint_count; ++j)
    if (gt.valid[j]) z_sum += o.ground_truth->joint(o.gt_frame, j).z(), ++z_n;
  if (u1 < u0) u0 = 0, u1 = camera.width_px, v0 = 0, v1 = camera.height_px;
  const double side = std::max({u1 - u0, v1 - v0, 40.0}) * 1.3;
  const double cu = 0.5 * (u0 + u1), cv_ = 0.5 * (v0 + v1);
  const double x0 = cu - side / 2, y0 = cv_ - side / 2, scale = o.size_px / side;

  // Outside the image: dark blue, so that a hand cut by the image border reads as such; no reading: black.
  cv::Mat img(o.size_px, o.size_px, CV_8UC3, cv::Scalar(25, 25, 25));
  for (int y = 0; y < o.size_px; ++y)
    for (int x = 0; x < o.size_px; ++x) {
      const double u = x0 + (x + 0.5) / scale, v = y0 + (y + 0.5) / scale;
      if (!camera.contains(u, v)) img.at<cv::Vec3b>(y, x) = cv::Vec3b(70, 45, 25);
    }
  if (o.depth) {
    // Near = bright, over the hand's depth range around the annotated joints' mean depth.
    const double zc = z_n ? z_sum / z_n : 500.0, near = zc - 150, range = 300;
    for (int y = 0; y < o.size_px; ++y)
      for (int x = 0; x < o.size_px; ++x) {
        const int u = static_cast<int>(std::floor(x0 + (x + 0.5) / scale));
        const int v = static_cast<int>(std::floor(y0 + (y + 0.5) / scale));
        if (u < 0 || v < 0 || u >= o.depth->width() || v >= o.depth->height() || !o.depth->valid(u, v)) continue;
        const double t = std::clamp((o.depth->depth_mm(u, v) - near) / range, 0.0, 1.0);
        const auto g = static_cast<unsigned char>(235 - 175 * t);
        img.at<cv::Vec3b>(y, x) = cv::Vec3b(g, g, g);
      }
  }
  auto at = [&](const cv::Point2d& uv) { return cv::Point(cvRound((uv.x - x0) * scale), cvRound((uv.y - y0) * scale)); };
  auto draw = [&](const Skeleton& s, const cv::Scalar& colour) {
    for (std::size_t j = 0; j < s.uv.size(); ++j) {
      const int p = o.layout->parent(static_cast<int>(j));
      if (s.valid[j] && p >= 0 && s.valid[p]) cv::line(img, at(s.uv[j]), at(s.uv[p]), colour, 2, cv::LINE_AA);
    }
    for (std::size_t j = 0; j < s.uv.size(); ++j)
      if (s.valid[j]) cv::circle(img, at(s.uv[j]), 3, colour, cv::FILLED, cv::LINE_AA);
  };
  const cv::Scalar green(60, 200, 60), red(60, 60, 230), yellow(40, 220, 250);  // BGR
  draw(gt, green);
  draw(pred, red);
  if (o.worst_joint >= 0 && gt.valid[o.worst_joint]) {
    cv::circle(img, at(gt.uv[o.worst_joint]), 9, yellow, 2, cv::LINE_AA);
    if (pred.valid[o.worst_joint]) cv::line(img, at(gt.uv[o.worst_joint]), at(pred.uv[o.worst_joint]), yellow, 1, cv::LINE_AA);
  }
  cv::rectangle(img, cv::Point(0, 0), cv::Point(o.size_px, 38), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(img, o.caption, cv::Point(6, 15), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::putText(img, "ground truth", cv::Point(6, 32), cv::FONT_HERSHEY_SIMPLEX, 0.42, green, 1, cv::LINE_AA);
  cv::putText(img, "prediction", cv::Point(110, 32), cv::FONT_HERSHEY_SIMPLEX, 0.42, red, 1, cv::LINE_AA);
  cv::putText(img, o.depth ? "worst joint" : "worst joint (no depth)", cv::Point(200, 32), cv::FONT_HERSHEY_SIMPLEX, 0.42,
              yellow, 1, cv::LINE_AA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw core::Error("frame overlay: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

}  // namespace hf::eval
