#include "models/fingertip/fingertip_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace hf::fingertip {

namespace {

double angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float la = a.norm(), lb = b.norm();
  if (la <= 0 || lb <= 0) return 180.0;
  return std::acos(std::clamp(a.dot(b) / (la * lb), -1.0f, 1.0f)) * 180.0 / std::numbers::pi;
}

struct Context {
  const HandBlob& blob;
  const ContourPoints& contour;
  const PalmCircle& palm;
  const FingertipSettings& s;
  int width_px, height_px;

  // Tips on the frame border or on the arm side of the palm are not fingertips.
  const char* position_test(int i) const {
    const cv::Point& p = contour.pixel(i);
    if (p.x <= 1 || p.y <= 1 || p.x >= width_px - 2 || p.y >= height_px - 2) return "frame border";
    if (blob.base.at<std::uint8_t>(p.y, p.x)) return "arm base";
    const cv::Point2d dir = cv::Point2d(p) - cv::Point2d(palm.center_px);
    const cv::Point2d arm = blob.arm_anchor_px - cv::Point2d(palm.center_px);
    const double n = std::hypot(dir.x, dir.y) * std::hypot(arm.x, arm.y);
    if (n > 0 && dir.dot(arm) / n > std::cos(s.min_angle_from_arm_deg * std::numbers::pi / 180.0)) return "arm side";
    return nullptr;
  }
};

// A hull vertex sits on a corner of the fingertip; the tip proper is the contour point farthest
// from the palm centre within +/-refine_arc_mm of it.
int refine_tip(const Context& c, int i) {
  int best = i;
  float best_d = (c.contour.xyz_mm(i) - c.palm.center_mm).norm();
  for (int step : {-1, +1}) {
    const int end = c.contour.walk(i, step, c.s.refine_arc_mm);
    for (int j = i; j != end; j = c.contour.wrap(j + step)) {
      const float d = (c.contour.xyz_mm(j) - c.palm.center_mm).norm();
      if (d > best_d) {
        best_d = d;
        best = j;
      }
    }
  }
  return best;
}

FingertipCandidate evaluate(const Context& c, int hull_vertex, int defect_far, int defect_other) {
  FingertipCandidate k;
  const int tip = refine_tip(c, hull_vertex);
  k.contour_index = tip;
  k.defect_index = defect_far;
  const Eigen::Vector3f& t = c.contour.xyz_mm(tip);
  const Eigen::Vector3f& f = c.contour.xyz_mm(defect_far);
  const Eigen::Vector3f& o = c.contour.xyz_mm(defect_other);
  auto& x = k.features;
  x.finger_length_mm = (t - f).norm();
  x.defect_to_palm_mm = (f - c.palm.center_mm).norm();
  x.tip_slope_deg = angle_deg(t - c.palm.center_mm, t - f);
  x.defect_angle_deg = angle_deg(t - f, o - f);
  x.local_angle_deg = c.contour.angle_deg(tip, c.s.local_curvature_mm);
  x.nonlocal_angle_deg = c.contour.angle_deg(tip, c.s.nonlocal_curvature_mm);
  x.tip_to_palm_ratio = c.palm.radius_mm > 0 ? (t - c.palm.center_mm).norm() / c.palm.radius_mm : 0;
  const auto& s = c.s;
  if (const char* why = c.position_test(tip)) k.rejected_by = why;
  else if (x.finger_length_mm < s.min_finger_length_mm) k.rejected_by = "finger too short";
  else if (x.finger_length_mm > s.max_finger_length_mm) k.rejected_by = "finger too long";
  else if (x.defect_to_palm_mm < s.min_defect_to_palm_mm) k.rejected_by = "defect too near the palm";
  else if (x.defect_to_palm_mm > s.max_defect_to_palm_mm) k.rejected_by = "defect too far from the palm";
  else if (x.tip_slope_deg > s.max_tip_slope_deg) k.rejected_by = "tip slope";
  else if (x.defect_angle_deg > s.max_defect_angle_deg) k.rejected_by = "defect angle";
  else if (x.local_angle_deg > s.max_local_angle_deg) k.rejected_by = "local curvature";
  else if (x.nonlocal_angle_deg > s.max_nonlocal_angle_deg) k.rejected_by = "non-local curvature";
  else if (x.tip_to_palm_ratio < s.min_tip_to_palm_ratio) k.rejected_by = "too near the palm";
  else k.accepted = true;
  return k;
}

// Walk from `tip` in direction `step` over the palm-distance profile of the contour: down to the
// first valley (the point where the distance has risen `hysteresis_mm` above its running minimum
// ends it), then up to the next peak (ended the same way). The valley plays the defect's deepest
// point, the peak the defect's other hull point (the neighbouring finger). Bounded by `max_arc_mm`.
std::pair<int, int> valley_and_peak(const Context& c, int tip, int step, double hysteresis_mm, double max_arc_mm) {
  auto d = [&](int j) { return (c.contour.xyz_mm(j) - c.palm.center_mm).norm(); };
  const int n = c.contour.size();
  int j = tip, valley = tip, peak = -1;
  float lo = d(tip), hi = 0;
  double arc = 0;
  for (int k = 0; k < n && arc < max_arc_mm; ++k) {
    arc += step > 0 ? (c.contour.xyz_mm(j + 1) - c.contour.xyz_mm(j)).norm()
                    : (c.contour.xyz_mm(j - 1) - c.contour.xyz_mm(j)).norm();
    j = c.contour.wrap(j + step);
    const float dj = d(j);
    if (peak < 0) {
      if (dj < lo) {
        lo = dj;
        valley = j;
      } else if (dj > lo + hysteresis_mm) {
        peak = j;
        hi = dj;
      }
    } else if (dj > hi) {
      hi = dj;
      peak = j;
    } else if (dj < hi - hysteresis_mm) {
      break;
    }
  }
  return {valley, peak < 0 ? j : peak};
}

// k-curvature candidates: contour points whose angle over +/-local_curvature_mm is below
// max_curvature_peak_angle_deg (stricter than a hull vertex's test: these have no hull support), convex, and the farthest from the palm within +/-curvature_peak_arc_mm. A
// finger bent towards the camera or seen against the palm leaves no convex-hull vertex, yet its
// silhouette still turns sharply at the tip. Each is evaluated against the valley and peak on
// either side, as a hull vertex is against its two defects.
std::vector<int> curvature_peaks(const Context& c) {
  const int n = c.contour.size();
  std::vector<double> angle(n);
  std::vector<float> palm_d(n);
  for (int i = 0; i < n; ++i) {
    angle[i] = c.contour.angle_deg(i, c.s.local_curvature_mm);
    palm_d[i] = (c.contour.xyz_mm(i) - c.palm.center_mm).norm();
  }
  std::vector<int> peaks;
  for (int i = 0; i < n; ++i) {
    if (angle[i] > c.s.max_curvature_peak_angle_deg) continue;
    // Convex turns only: a tip's chord midpoint lies inside the finger, a valley's outside the hand.
    const cv::Point2d mid = 0.5 * (cv::Point2d(c.contour.pixel(c.contour.walk(i, -1, c.s.local_curvature_mm))) +
                                   cv::Point2d(c.contour.pixel(c.contour.walk(i, +1, c.s.local_curvature_mm))));
    const int mu = static_cast<int>(std::lround(mid.x)), mv = static_cast<int>(std::lround(mid.y));
    if (mu < 0 || mv < 0 || mu >= c.width_px || mv >= c.height_px || !c.blob.mask.at<std::uint8_t>(mv, mu)) continue;
    bool best = true;
    for (int step : {-1, +1}) {
      const int end = c.contour.walk(i, step, c.s.curvature_peak_arc_mm);
      for (int j = c.contour.wrap(i + step); j != end && best; j = c.contour.wrap(j + step))
        // Ties go to the lower index so that a plateau yields one peak.
        if (palm_d[j] > palm_d[i] || (palm_d[j] == palm_d[i] && j < i)) best = false;
    }
    if (best) peaks.push_back(i);
  }
  return peaks;
}

// The one-finger special case (no defect-based tip): farthest hull point, sharp over
// +/-one_finger_curvature_mm, finger width (distance between the contour points
// one_finger_width_arc_mm either side of the tip) within the width window.
FingertipCandidate one_finger(const Context& c, const std::vector<int>& hull) {
  FingertipCandidate best;
  float best_d = -1;
  for (int i : hull) {
    if (c.position_test(i)) continue;
    const float d = (c.contour.xyz_mm(i) - c.palm.center_mm).norm();
    if (d > best_d) {
      best_d = d;
      best.contour_index = i;
    }
  }
  if (best.contour_index < 0) {
    best.rejected_by = "no hull point off the arm";
    return best;
  }
  const int i = best.contour_index;
  auto& x = best.features;
  x.local_angle_deg = c.contour.angle_deg(i, c.s.local_curvature_mm);
  x.nonlocal_angle_deg = c.contour.angle_deg(i, c.s.one_finger_curvature_mm);
  x.tip_to_palm_ratio = c.palm.radius_mm > 0 ? best_d / c.palm.radius_mm : 0;
  const double width_mm =
      (c.contour.xyz_mm(c.contour.walk(i, -1, c.s.one_finger_width_arc_mm)) -
       c.contour.xyz_mm(c.contour.walk(i, +1, c.s.one_finger_width_arc_mm))).norm();
  x.finger_length_mm = width_mm;  // reported in the length slot: the width is this case's size test
  if (x.nonlocal_angle_deg > c.s.one_finger_max_angle_deg) best.rejected_by = "one finger: curvature";
  else if (width_mm < c.s.one_finger_min_width_mm || width_mm > c.s.one_finger_max_width_mm)
    best.rejected_by = "one finger: width";
  else if (x.tip_to_palm_ratio < c.s.min_tip_to_palm_ratio) best.rejected_by = "one finger: too near the palm";
  else best.accepted = true;
  return best;
}

}  // namespace

FingertipDetection detect_fingertips(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm,
                                     const FingertipSettings& settings, int width_px, int height_px) {
  FingertipDetection out;
  if (contour.size() < 8 || palm.radius_mm <= 0) return out;
  std::vector<cv::Point> pts(contour.size());
  for (int i = 0; i < contour.size(); ++i) pts[i] = contour.pixel(i);
  std::vector<int> hull;
  cv::convexHull(pts, hull, false, false);
  std::vector<cv::Vec4i> defects;
  if (hull.size() >= 4) {
    // OpenCV needs the hull indices in contour order; a non-monotonic hull (a self-touching
    // contour) makes convexityDefects throw, and then only the one-finger case remains.
    std::sort(hull.begin(), hull.end());
    try {
      cv::convexityDefects(pts, hull, defects);
    } catch (const cv::Exception&) {
      defects.clear();
    }
  }
  const Context ctx{blob, contour, palm, settings, width_px, height_px};
  for (const cv::Vec4i& d : defects) {
    out.candidates.push_back(evaluate(ctx, d[0], d[2], d[1]));
    out.candidates.push_back(evaluate(ctx, d[1], d[2], d[0]));
  }
  if (settings.curvature_candidates)
    for (int i : curvature_peaks(ctx))
      for (int step : {-1, +1}) {
        const auto [valley, peak] =
            valley_and_peak(ctx, i, step, settings.valley_hysteresis_mm, settings.max_finger_length_mm);
        out.candidates.push_back(evaluate(ctx, i, valley, peak));
        out.candidates.back().from_curvature = true;
      }
  // Merge accepted candidates that are one fingertip (neighbouring defects share their hull point,
  // a curvature peak repeats a hull vertex), keeping those farthest from the palm first. Distances
  // Hull candidates go first, curvature peaks fill the remaining slots. Distances
  // are taken in the image and converted to mm at the palm's scale (radius_px / radius_mm): the
  // depths of rim pixels mix finger and background, so two pixels of one tip can be 30 mm apart in
  // 3D and would both survive a 3D merge (then the five-tip cap drops a real finger).
  std::vector<int> accepted;
  std::vector<bool> from_curvature(contour.size(), true);
  for (const auto& k : out.candidates)
    if (k.accepted) {
      accepted.push_back(k.contour_index);
      if (!k.from_curvature) from_curvature[k.contour_index] = false;
    }
  const double mm_per_px = palm.radius_px > 0 ? palm.radius_mm / palm.radius_px : 1.0;
  auto image_mm = [&](const cv::Point& a, const cv::Point& b) { return std::hypot(a.x - b.x, a.y - b.y) * mm_per_px; };
  auto palm_dist = [&](int i) { return image_mm(contour.pixel(i), palm.center_px); };
  std::stable_sort(accepted.begin(), accepted.end(), [&](int a, int b) {
    if (from_curvature[a] != from_curvature[b]) return !from_curvature[a];
    return palm_dist(a) > palm_dist(b);
  });
  for (int i : accepted) {
    bool duplicate = false;
    for (int j : out.fingertips)
      if (image_mm(contour.pixel(i), contour.pixel(j)) < settings.merge_distance_mm) duplicate = true;
    if (!duplicate && static_cast<int>(out.fingertips.size()) < settings.max_fingertips) out.fingertips.push_back(i);
  }
  if (out.fingertips.empty()) {
    FingertipCandidate k = one_finger(ctx, hull);
    if (k.accepted) {
      out.fingertips.push_back(k.contour_index);
      out.one_finger_case = true;
    }
    out.candidates.push_back(k);
  }
  return out;
}

}  // namespace hf::fingertip
