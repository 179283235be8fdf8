#include "models/hand/joint_limits.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>

namespace hf::hand {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}

JointLimits JointLimits::anatomical() {
  JointLimits l;
  l.set("thumb_cmc_flex", {-20, 45});
  l.set("thumb_cmc_abd", {-25, 45});
  l.set("thumb_mcp_flex", {-15, 55});
  l.set("thumb_ip_flex", {-15, 80});
  for (const char* f : {"index", "middle", "ring", "pinky"}) {
    const std::string s(f);
    const bool outer = s == "index" || s == "pinky";
    l.set(s + "_mcp_flex", {-30, 90});
    l.set(s + "_mcp_abd", outer ? AngleRangeDeg{-25, 25} : AngleRangeDeg{-20, 20});
    l.set(s + "_pip_flex", {-5, 110});
    l.set(s + "_dip_flex", {-15, 90});
  }
  return l;
}

const AngleRangeDeg& JointLimits::range(std::string_view dof_name) const {
  return ranges_.at(articulation_dof_index(dof_name));
}

void JointLimits::set(std::string_view dof_name, AngleRangeDeg r) {
  if (r.min_deg > r.max_deg)
    throw core::Error(fmt::format("joint limit {}: min {} deg exceeds max {} deg", dof_name, r.min_deg, r.max_deg));
  ranges_.at(articulation_dof_index(dof_name)) = r;
}

int JointLimits::clamp(HandPose& pose) const {
  int changed = 0;
  for (int i = 0; i < kArticulationDofs; ++i) {
    const double c = std::clamp(pose.angles_rad[i], ranges_[i].min_deg * kRadPerDeg, ranges_[i].max_deg * kRadPerDeg);
    if (c != pose.angles_rad[i]) ++changed;
    pose.angles_rad[i] = c;
  }
  return changed;
}

bool JointLimits::contains(const HandPose& pose) const {
  for (int i = 0; i < kArticulationDofs; ++i)
    if (pose.angles_rad[i] < ranges_[i].min_deg * kRadPerDeg - 1e-12 ||
        pose.angles_rad[i] > ranges_[i].max_deg * kRadPerDeg + 1e-12)
      return false;
  return true;
}

}  // namespace hf::hand
