#include "eval/predict/hso_golden_energy.hpp"

#include <algorithm>
#include <cmath>

namespace hf::predict {

HsoGoldenEnergy::HsoGoldenEnergy(std::shared_ptr<const hand::HandKinematics> kinematics, double truncation_mm)
    : renderer_(std::move(kinematics)), truncation_mm_(truncation_mm) {}

double HsoGoldenEnergy::operator()(const hso::ObservedFrame& frame, const hand::HandPose& pose) {
  renderer_.set_pose(pose);
  labeling::RenderSettings settings;
  const labeling::RenderedFrame r = renderer_.render(frame.camera, settings);
  ++renders_;
  const int u0 = std::min(frame.box_u0, r.region.u0), v0 = std::min(frame.box_v0, r.region.v0);
  const int u1 = std::max(frame.box_u1, r.region.u1), v1 = std::max(frame.box_v1, r.region.v1);
  const float tau = static_cast<float>(truncation_mm_);
  double e = 0;
  for (int v = std::max(0, v0); v < std::min(frame.height_px, v1); ++v) {
    double row = 0;
    for (int u = std::max(0, u0); u < std::min(frame.width_px, u1); ++u) {
      const std::size_t i = frame.index(u, v);
      const bool observed = frame.silhouette[i] != 0, rendered = r.depth.valid(u, v);
      if (observed && rendered) row += std::min(std::fabs(r.depth.depth_mm(u, v) - frame.hand_depth_mm[i]), tau);
      else if (observed || rendered) row += tau;
    }
    e += row;
  }
  return e;
}

}  // namespace hf::predict
