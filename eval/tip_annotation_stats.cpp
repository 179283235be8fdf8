#include "eval/tip_annotation_stats.hpp"

#include "datasets/core/error.hpp"
#include "models/fingertip/tip_surface_depth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

namespace {

constexpr std::array<const char*, 5> kFingerNames{"thumb", "index", "middle", "ring", "pinky"};

bool in_mask(const cv::Mat& mask, const datasets::DepthImage& depth, int u, int v) {
  return u >= 0 && v >= 0 && u < mask.cols && v < mask.rows && mask.at<std::uint8_t>(v, u) && depth.valid(u, v);
}

// The blob holding most of the visible annotated tips (ties: the larger blob).
const fingertip::HandBlob* blob_of_tips(const std::vector<fingertip::HandModelEstimator::BlobWithFeature>& blobs,
                             const std::vector<Eigen::Vector2d>& tips_px) {
  const fingertip::HandBlob* best = nullptr;
  int best_hits = -1;
  for (const auto& b : blobs) {
    int hits = 0;
    for (const auto& t : tips_px) {
      const int u = static_cast<int>(std::lround(t.x())), v = static_cast<int>(std::lround(t.y()));
      bool near = false;
      for (int dv = -3; dv <= 3 && !near; ++dv)
        for (int du = -3; du <= 3 && !near; ++du) {
          const int x = u + du, y = v + dv;
          near = x >= 0 && y >= 0 && x < b.blob.mask.cols && y < b.blob.mask.rows && b.blob.mask.at<std::uint8_t>(y, x);
        }
      hits += near;
    }
    if (hits > best_hits || (hits == best_hits && best && b.blob.pixel_count > best->pixel_count)) {
      best_hits = hits;
      best = &b.blob;
    }
  }
  return best;
}

}  // namespace

std::vector<TipAnnotationSample> measure_tip_annotations(const datasets::Frame& frame, const std::vector<int>& tips,
                                                         const std::vector<int>& dips,
                                                         const eval::FingertipFlags& visible,
                                                         const fingertip::HandModelEstimator& estimator,
                                                         const TipAnnotationSettings& s) {
  if (tips.size() != 5 || dips.size() != 5)
    throw core::Error(fmt::format("tip annotation statistics: {} tip and {} DIP joints given, 5 each needed", tips.size(),
                            dips.size()));
  std::vector<Eigen::Vector2d> tip_px(5), dip_px(5);
  std::vector<Eigen::Vector2d> visible_px;
  for (int f = 0; f < 5; ++f) {
    for (int j : {tips[f], dips[f]})
      if (j < 0 || j >= frame.joints.size())
        throw core::Error(fmt::format("{}: frame has no joint {} (finger {})", frame.id, j, kFingerNames[f]));
    tip_px[f] = frame.camera.xyz_to_uvd(Eigen::Vector3d(frame.joints.xyz_mm.col(tips[f]))).head<2>();
    dip_px[f] = frame.camera.xyz_to_uvd(Eigen::Vector3d(frame.joints.xyz_mm.col(dips[f]))).head<2>();
    if (visible[f]) visible_px.push_back(tip_px[f]);
  }
  std::vector<TipAnnotationSample> out;
  if (visible_px.empty()) return out;
  const auto blobs = estimator.blob_features(frame.depth, frame.camera);
  const fingertip::HandBlob* blob = blob_of_tips(blobs, visible_px);
  if (!blob) return out;
  const cv::Mat& mask = blob->mask;
  const datasets::DepthImage& depth = frame.depth;
  const datasets::Camera& cam = frame.camera;
  for (int f = 0; f < 5; ++f) {
    if (!visible[f]) continue;
    TipAnnotationSample k;
    k.folder = frame.sequence;
    k.finger = f;
    const double z = frame.joints.xyz_mm.col(tips[f]).z();
    const Eigen::Vector2d a = tip_px[f];
    const int au = static_cast<int>(std::lround(a.x())), av = static_cast<int>(std::lround(a.y()));
    const double surface = fingertip::median_surface_depth_mm(au, av, s.surface_radius_px, [&](int u, int v) {
      return in_mask(mask, depth, u, v) ? depth.depth_mm(u, v) : 0.0f;
    });
    k.has_surface = surface > 0;
    if (k.has_surface) k.depth_behind_surface_mm = z - surface;
    Eigen::Vector2d dir = tip_px[f] - dip_px[f];
    if (dir.norm() >= 2.0) {
      dir.normalize();
      const double scale_mm = k.has_surface ? surface : z;
      // mm per px along `dir` at this depth: |(du / fx, dv / fy)| * Z.
      const double mm_per_px = scale_mm * std::hypot(dir.x() / cam.fx_px, dir.y() / cam.fy_px);
      const double max_px = s.max_walk_mm / mm_per_px;
      auto pixel = [&](double t) {
        return std::pair{static_cast<int>(std::lround(a.x() + t * dir.x())),
                         static_cast<int>(std::lround(a.y() + t * dir.y()))};
      };
      if (in_mask(mask, depth, au, av)) {
        // Forward to the finger's end: the silhouette or a depth step.
        double last = 0;
        float prev = depth.depth_mm(au, av);
        bool ended = false;
        for (double t = 0.5; t <= max_px; t += 0.5) {
          const auto [u, v] = pixel(t);
          if (!in_mask(mask, depth, u, v)) {
            ended = true;
            break;
          }
          const float d = depth.depth_mm(u, v);
          if (std::abs(d - prev) > s.depth_edge_mm) {
            ended = k.ends_at_depth_edge = true;
            break;
          }
          prev = d;
          last = t;
        }
        if (ended) {
          k.has_inset = true;
          k.inset_mm = last * mm_per_px;
        }
      } else {
        // Off the finger: back along the finger until the blob is reached.
        for (double t = 0.5; t <= max_px; t += 0.5) {
          const auto [u, v] = pixel(-t);
          if (in_mask(mask, depth, u, v)) {
            k.has_inset = true;
            k.inset_mm = -t * mm_per_px;
            break;
          }
        }
      }
    }
    out.push_back(k);
  }
  return out;
}

nlohmann::json TipAnnotationSummary::to_json() const {
  return {{"group", group},
          {"visible_tips", tips},
          {"annotated_z_minus_surface_depth_mm", depth_behind_surface_mm.to_json()},
          {"annotated_pixel_to_finger_end_along_finger_mm", inset_mm.to_json()},
          {"finger_end_at_depth_edge_not_silhouette", ends_at_depth_edge}};
}

std::vector<TipAnnotationSummary> summarise_tip_annotations(const std::vector<TipAnnotationSample>& samples) {
  std::vector<std::string> groups{"all"};
  for (const auto& k : samples)
    if (std::find(groups.begin(), groups.end(), k.folder) == groups.end()) groups.push_back(k.folder);
  for (const char* f : kFingerNames) groups.emplace_back(f);
  std::vector<TipAnnotationSummary> out;
  for (const std::string& g : groups) {
    TipAnnotationSummary s;
    s.group = g;
    std::vector<double> behind, inset;
    for (const auto& k : samples) {
      if (g != "all" && g != k.folder && g != kFingerNames[k.finger]) continue;
      ++s.tips;
      if (k.has_surface) behind.push_back(k.depth_behind_surface_mm);
      if (k.has_inset) inset.push_back(k.inset_mm);
      s.ends_at_depth_edge += k.ends_at_depth_edge;
    }
    s.depth_behind_surface_mm = Distribution::of(std::move(behind));
    s.inset_mm = Distribution::of(std::move(inset));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace hf::eval
