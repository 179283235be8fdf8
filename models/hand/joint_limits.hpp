#pragma once
// Anatomical ranges of motion of the 20 articulation DoFs, as named settings in degrees.
//
// Defaults follow the normal active ranges of the American Academy of Orthopaedic Surgeons
// (Joint Motion: Method of Measuring and Recording, 1965; as tabulated in Hume et al., J Hand Surg
// 15A, 1990) with the hyperextension allowances used for hand tracking by Lee & Kunii (1995) and
// Cobos et al. (IROS 2008), widened by 5 degrees of hyperextension where the bundled asset's own
// rest pose needs it (hf-rig prints the rest angles):
//   finger MCP flexion -30..90, MCP abduction -20..20 (index and pinky -25..25), PIP -5..110,
//   DIP -15..90; thumb CMC flexion -20..45 and abduction -25..45 (relative to the asset's rest
//   thumb), thumb MCP -15..55, thumb IP -15..80.
#include "models/hand/hand_pose.hpp"

#include <array>
#include <string_view>

namespace hf::hand {

struct AngleRangeDeg {
  double min_deg = 0, max_deg = 0;
};

class JointLimits {
 public:
  static JointLimits anatomical();  // the defaults above

  const AngleRangeDeg& range(int dof) const { return ranges_.at(dof); }
  const AngleRangeDeg& range(std::string_view dof_name) const;
  void set(std::string_view dof_name, AngleRangeDeg range);  // throws for unknown names or min > max
  // Clamps every articulation angle of `pose` into its range; returns how many were changed.
  int clamp(HandPose& pose) const;
  bool contains(const HandPose& pose) const;

 private:
  std::array<AngleRangeDeg, kArticulationDofs> ranges_{};
};

}  // namespace hf::hand
