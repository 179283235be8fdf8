#include "models/cdo/forced_failure.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hf::cdo {

HandBodies turned_about_view_axis(const HandBodies& hand, double roll_deg) {
  if (!std::isfinite(roll_deg) || std::abs(roll_deg) > 180)
    throw core::Error(fmt::format("forced failure: roll {} deg must be in [-180, 180]", roll_deg));
  if (hand.bodies.size() != static_cast<std::size_t>(kBodyCount))
    throw core::Error(fmt::format("forced failure: the hand has {} bodies, not {}", hand.bodies.size(), kBodyCount));
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(roll_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d pivot = hand.bodies[0].frame_origin_mm();
  HandBodies out = hand;
  for (RigidBody& b : out.bodies) {
    b.centre_mm = pivot + turn * (b.centre_mm - pivot);
    b.orientation = (turn * b.orientation).normalized();
    b.velocity_mm_per_s.setZero();
    b.angular_velocity_rad_per_s.setZero();
    b.update_world_inertia();
  }
  return out;
}

}  // namespace hf::cdo
