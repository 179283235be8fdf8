#include "models/fingertip/hand_model.hpp"

namespace hf::fingertip {

namespace {
nlohmann::json keypoint_json(const Keypoint& k) {
  return {{"xyz_mm", {k.xyz_mm.x(), k.xyz_mm.y(), k.xyz_mm.z()}}, {"uv_px", {k.uv_px.x(), k.uv_px.y()}},
          {"valid", k.valid}, {"held_from_earlier_frame", k.held}};
}
}  // namespace

nlohmann::json BlobChoiceRecord::to_json() const {
  return {{"confidence", confidence},
          {"median_depth_mm", median_depth_mm},
          {"palm_radius_mm", palm_radius_mm},
          {"base_width_mm", base_width_mm},
          {"palm_center_px", {palm_center_px.x(), palm_center_px.y()}},
          {"pixel_count", pixel_count},
          {"classifier_passes", classifier_passes},
          {"palm_radius_in_range", palm_in_range},
          {"base_forearm_wide", base_forearm_wide},
          {"near_previous_hand", near_previous_hand},
          {"score", score}};
}

nlohmann::json StageReport::to_json() const {
  nlohmann::json blob_list = nlohmann::json::array();
  for (const auto& b : blobs) blob_list.push_back(b.to_json());
  return {{"blobs", blob_list},
          {"chosen_blob", chosen_blob},{"planes_removed", planes_removed},
          {"plane_pixels_removed", plane_pixels_removed},
          {"blobs_in_area_window", blobs_in_area_window},
          {"blob_areas_rejected_m2", blob_areas_rejected_m2},
          {"blob_confidences", blob_confidences},
          {"fingertip_candidates", candidates},
          {"fingertip_candidates_accepted", candidates_accepted},
          {"candidate_rejections", [&] {
             nlohmann::json r = nlohmann::json::object();
             for (const auto& c : candidate_records)
               if (!c.accepted) r[c.rejected_by] = r.value(c.rejected_by, 0) + 1;
             return r;
           }()}};
}

std::vector<Eigen::Vector3d> HandModel::detected_fingertips_mm() const {
  std::vector<Eigen::Vector3d> out;
  for (const auto& k : fingertips)
    if (k.valid && !k.held) out.push_back(k.xyz_mm);
  return out;
}

const std::array<const char*, 8>& HandModel::keypoint_names() {
  static const std::array<const char*, 8> names{"fingertip_0", "fingertip_1", "fingertip_2", "fingertip_3",
                                                "fingertip_4", "palm_center", "wrist_0",     "wrist_1"};
  return names;
}

nlohmann::json HandModel::to_json() const {
  nlohmann::json j;
  j["found"] = found;
  j["confidence"] = confidence;
  j["detected_fingertips"] = detected_fingertips;
  j["one_finger_case"] = one_finger_case;
  j["palm_radius_mm"] = palm_radius_mm;
  nlohmann::json kp = nlohmann::json::array();
  for (const auto& k : fingertips) kp.push_back(keypoint_json(k));
  kp.push_back(keypoint_json(palm_center));
  kp.push_back(keypoint_json(wrist[0]));
  kp.push_back(keypoint_json(wrist[1]));
  j["keypoints"] = kp;
  j["stages"] = report.to_json();
  return j;
}

}  // namespace hf::fingertip
