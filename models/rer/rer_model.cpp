#include "models/rer/rer_model.hpp"

#include "models/rer/depth_features.hpp"

namespace hf::rer {

datasets::JointPositions refine_joints(const RerModel& model, const datasets::Frame& frame, const datasets::JointPositions& joints,
                                       int tiers) {
  for (int j = 0; j < joints.size(); ++j)
    if (!joints.valid[j] || !joints.xyz_mm.col(j).allFinite()) return joints;
  datasets::JointPositions out = joints;
  const std::size_t k_end = tiers < 0 ? model.tiers.size() : std::min(model.tiers.size(), static_cast<std::size_t>(tiers));
  Eigen::VectorXf x(model.offsets_mm.cols());
  for (std::size_t k = 0; k < k_end; ++k) {
    const Tier& t = model.tiers[k];
    read_features(frame, out.xyz_mm, model.offsets_mm, model.depth_range_mm, x.data());
    const Eigen::VectorXf update = t.w * x + t.c;
    out.xyz_mm += model.settings.cascade.step_fraction * Eigen::Map<const Eigen::Matrix3Xf>(update.data(), 3, out.size()).cast<double>();
  }
  return out;
}

}  // namespace hf::rer
