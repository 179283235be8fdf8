#include "models/fingertip/hand_blobs.hpp"

#include <opencv2/imgproc.hpp>
#include <cmath>
#include <vector>

namespace hf::fingertip {

namespace {

constexpr int kNeighbours[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};

bool usable(const PixelCloud& c, int u, int v, const BlobSettings& s) {
  return c.ok(u, v) && c.depth_mm(u, v) <= s.max_depth_mm;
}

}  // namespace

BlobSearchResult find_hand_blobs(const PixelCloud& cloud, const datasets::Camera& camera, const BlobSettings& settings) {
  BlobSearchResult result;
  const int w = cloud.width_px, h = cloud.height_px;
  std::vector<int> label(static_cast<std::size_t>(w) * h, -1);
  std::vector<int> geodesic(label.size(), 0);
  const float jump = static_cast<float>(settings.max_depth_jump_mm);
  const double area_scale = 1e-6 / (camera.fx_px * camera.fy_px);
  int next_label = 0;
  std::vector<int> members;
  std::vector<int> queue;  // breadth-first: read from `head`, append at the back
  for (int v0 = h - 1; v0 >= std::max(0, h - settings.seed_rows_px); --v0)
    for (int u0 = 0; u0 < w; ++u0) {
      if (!usable(cloud, u0, v0, settings) || label[cloud.index(u0, v0)] >= 0) continue;
      // Breadth-first so that `geodesic` is the pixel distance from the bottom seeds; every seed of
      // the same cluster in the bottom rows starts at distance 0.
      const int id = next_label++;
      members.clear();
      queue.clear();
      const int start = static_cast<int>(cloud.index(u0, v0));
      label[start] = id;
      queue.push_back(start);
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        members.push_back(i);
        const int u = i % w, v = i / w;
        const float d = cloud.xyz_mm[i].z();
        for (const auto& o : kNeighbours) {
          const int a = u + o[0], b = v + o[1];
          if (!usable(cloud, a, b, settings)) continue;
          const int k = static_cast<int>(cloud.index(a, b));
          if (label[k] >= 0 || std::abs(cloud.xyz_mm[k].z() - d) > jump) continue;
          label[k] = id;
          queue.push_back(k);
        }
      }
      // Geodesic distance (8-neighbour steps inside the cluster) from all of its pixels in the seed
      // rows at once: a second breadth-first pass, because seed pixels reached late in the flood
      // (a forearm found through a desk) must still count as distance 0.
      queue.clear();
      for (int i : members) {
        geodesic[i] = -1;
        if (i / w >= h - settings.seed_rows_px) {
          geodesic[i] = 0;
          queue.push_back(i);
        }
      }
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        const int u = i % w, v = i / w;
        const float d = cloud.xyz_mm[i].z();
        for (const auto& o : kNeighbours) {
          const int a = u + o[0], b = v + o[1];
          if (a < 0 || b < 0 || a >= w || b >= h) continue;
          const int k = static_cast<int>(cloud.index(a, b));
          if (label[k] != id || geodesic[k] >= 0 || std::abs(cloud.xyz_mm[k].z() - d) > jump) continue;
          geodesic[k] = geodesic[i] + 1;
          queue.push_back(k);
        }
      }
      if (static_cast<int>(members.size()) < settings.min_pixels) continue;
      double cluster_area_m2 = 0;
      for (int i : members) cluster_area_m2 += cloud.xyz_mm[i].z() * cloud.xyz_mm[i].z() * area_scale;

      const float max_arm_sq = static_cast<float>(settings.max_arm_length_mm * settings.max_arm_length_mm);
      // The blob kept around far end `far`: pixels within max_arm_length_mm of it (forearm cut).
      auto cut_blob = [&](int far) {
        const Eigen::Vector3f far_p = cloud.xyz_mm[far];
        HandBlob blob;
        blob.mask = cv::Mat::zeros(h, w, CV_8U);
        blob.base = cv::Mat::zeros(h, w, CV_8U);
        blob.far_end_px = {far % w, far / w};
        blob.cluster_area_m2 = cluster_area_m2;
        int min_geo = geodesic[far];
        for (int i : members) {
          if (settings.max_arm_length_mm > 0 && (cloud.xyz_mm[i] - far_p).squaredNorm() > max_arm_sq) {
            blob.arm_cut = true;
            continue;
          }
          blob.mask.at<std::uint8_t>(i / w, i % w) = 255;
          const float d = cloud.xyz_mm[i].z();
          blob.area_m2 += d * d * area_scale;
          ++blob.pixel_count;
          min_geo = std::min(min_geo, geodesic[i]);
        }
        // The base: the band of kept pixels nearest the bottom seeds (the cut, or the bottom edge).
        cv::Point2d anchor(0, 0);
        int base_count = 0;
        for (int i : members) {
          const int u = i % w, v = i / w;
          if (!blob.mask.at<std::uint8_t>(v, u) || geodesic[i] > min_geo + 2) continue;
          blob.base.at<std::uint8_t>(v, u) = 255;
          anchor += cv::Point2d(u, v);
          ++base_count;
        }
        blob.arm_anchor_px = anchor / std::max(1, base_count);
        if (blob.area_m2 < settings.min_area_m2 || blob.area_m2 > settings.max_area_m2 ||
            blob.pixel_count < settings.min_pixels) {
          result.rejected_area_m2.push_back(blob.area_m2);
          return;
        }
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(blob.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
        if (contours.empty()) return;
        std::size_t best = 0;
        for (std::size_t c = 1; c < contours.size(); ++c)
          if (contours[c].size() > contours[best].size()) best = c;
        blob.contour = std::move(contours[best]);
        result.kept.push_back(std::move(blob));
      };
      int far = members.front();
      for (int i : members)
        if (geodesic[i] > geodesic[far]) far = i;
      // Further far ends: a forearm resting on a table joins the table's cluster, whose
      // geodesically farthest pixel can then lie on the table, and the cut around it drops the hand.
      // Each further end is the geodesically farthest pixel more than max_arm_length_mm (3D) from
      // every earlier end and at least min_far_end_geodesic_fraction of the farthest's geodesic
      // distance (the forearm near the bottom edge is not an end); each gets its own cut blob.
      std::vector<int> ends{far};
      while (settings.max_arm_length_mm > 0 && cluster_area_m2 > settings.max_cluster_area_m2 &&
             static_cast<int>(ends.size()) < settings.far_end_candidates) {
        const double min_geo_end = settings.min_far_end_geodesic_fraction * geodesic[far];
        int next = -1;
        for (int i : members) {
          if (geodesic[i] < min_geo_end || (next >= 0 && geodesic[i] <= geodesic[next])) continue;
          bool clear = true;
          for (int e : ends)
            if ((cloud.xyz_mm[i] - cloud.xyz_mm[e]).squaredNorm() <= max_arm_sq) {
              clear = false;
              break;
            }
          if (clear) next = i;
        }
        if (next < 0) break;
        ends.push_back(next);
      }
      for (int end : ends) cut_blob(end);
    }
  return result;
}

}  // namespace hf::fingertip
