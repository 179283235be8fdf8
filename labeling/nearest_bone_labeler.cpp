#include "labeling/nearest_bone_labeler.hpp"

#include "datasets/core/error.hpp"
#include "datasets/hand_parts.hpp"

#include <fmt/format.h>

namespace hf::labeling {

datasets::PartLabelImage label_by_nearest_bone(const std::vector<BoneSegment>& segments, const datasets::DepthImage& depth,
                                     const datasets::Camera& c, const std::vector<std::uint8_t>& mask) {
  const int w = depth.width(), h = depth.height();
  if (mask.size() != depth.size()) throw core::Error("nearest-bone labelling: the hand mask does not match the image size");
  datasets::PartLabelImage out{w, h, std::vector<std::uint8_t>(depth.size(), datasets::kBackgroundLabel)};
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t k = static_cast<std::size_t>(v) * w + u;
      if (!mask[k] || !depth.valid(u, v)) continue;
      const int s = nearest_segment(segments, c.uvd_to_xyz(Eigen::Vector3d(u, v, depth.depth_mm(u, v)))).first;
      if (s >= 0) out.labels[k] = segments[s].part;
    }
  return out;
}

LabelAgreement& LabelAgreement::operator+=(const LabelAgreement& o) {
  compared += o.compared;
  agreed += o.agreed;
  for (std::size_t i = 0; i < compared_per_part.size(); ++i) {
    compared_per_part[i] += o.compared_per_part[i];
    agreed_per_part[i] += o.agreed_per_part[i];
  }
  return *this;
}

LabelAgreement compare_labels(const datasets::PartLabelImage& a, const datasets::PartLabelImage& b) {
  if (a.labels.size() != b.labels.size()) throw core::Error("label comparison: the images differ in size");
  LabelAgreement out;
  for (std::size_t k = 0; k < a.labels.size(); ++k) {
    const std::uint8_t la = a.labels[k], lb = b.labels[k];
    if (la >= datasets::kLabelledPartCount || lb >= datasets::kLabelledPartCount) continue;
    ++out.compared;
    ++out.compared_per_part[la];
    if (la == lb) {
      ++out.agreed;
      ++out.agreed_per_part[la];
    }
  }
  return out;
}

}  // namespace hf::labeling
