#pragma once
// The canonical 21-joint hand skeleton and every benchmark's joint set, with the mappings
// between them.
//
// Canonical order: wrist, then MCP, PIP, DIP, tip for thumb, index, middle, ring, pinky.
// For the thumb the four names follow the other fingers' positions along the chain: thumb_mcp is
// the carpometacarpal (CMC) joint, thumb_pip the metacarpophalangeal joint, thumb_dip the
// interphalangeal joint.
//
// Joints without an exact canonical twin are defined here, once:
//   palm centre (ICVL "Palm", Dexter1 palm, NYU PALM_3) = midpoint of the wrist and the centroid
//     of the four finger MCPs:  palm = 0.5 wrist + 0.125 (mcp_index + mcp_middle + mcp_ring + mcp_pinky).
//     Inverted exactly, wrist = 2 palm - 0.25 sum(finger MCPs), which lets ICVL round-trip.
//   NYU PALM_1 / PALM_2 (the two wrist-side points) = wrist +/- 0.5 (mcp_pinky - mcp_index);
//     inverted, wrist = mean(PALM_1, PALM_2). NYU PALM_4..6 have no defined twin (invalid).
//   NYU finger joints: KNU3_A tip, KNU3_B and KNU2_A DIP, KNU2_B and KNU1_A PIP, KNU1_B MCP
//     (thumb: TH_KNU3_A tip, TH_KNU3_B IP, TH_KNU2_B MCP, TH_KNU1_B CMC); F1 is the pinky, F4 the index.
// ICVL's "root/mid/tip" are MCP/PIP/tip (thumb: MCP/IP/tip); ICVL has no DIPs, no thumb CMC and
// no wrist of its own. Dexter1 holds five tips and the palm centre.
#include "datasets/frame.hpp"
#include "datasets/joint_layout.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

namespace canonical {
enum Joint : int {
  kWrist = 0,
  kThumbMcp, kThumbPip, kThumbDip, kThumbTip,
  kIndexMcp, kIndexPip, kIndexDip, kIndexTip,
  kMiddleMcp, kMiddlePip, kMiddleDip, kMiddleTip,
  kRingMcp, kRingPip, kRingDip, kRingTip,
  kPinkyMcp, kPinkyPip, kPinkyDip, kPinkyTip,
  kCount
};
inline constexpr int kFingerCount = 5;  // thumb, index, middle, ring, pinky
inline constexpr int finger_joint(int finger, int level) { return 1 + 4 * finger + level; }  // level 0 MCP .. 3 tip
inline constexpr int fingertip(int finger) { return finger_joint(finger, 3); }
}  // namespace canonical

const JointLayout& canonical_layout();

// A benchmark's joint set with its mappings to and from the canonical skeleton.
struct BenchmarkJoints {
  JointLayout layout;
  JointMapping to_canonical;    // benchmark -> canonical (joints it cannot give are invalid)
  JointMapping from_canonical;  // canonical -> benchmark
  std::vector<int> fingertips;  // indices of the five tips in the benchmark layout, thumb first
};

// name: canonical, icvl, nyu (36), nyu14 (the standard evaluation subset), dexter1, cvar (MSRA order),
// mshd. Throws hf::core::Error for an unknown name.
const BenchmarkJoints& benchmark_joints(std::string_view name);
std::vector<std::string> benchmark_joint_set_names();

// NYU's 14 evaluation joints as indices into its 36 (0-based).
const std::vector<int>& nyu_evaluation_joints();

// Mapping between two benchmark joint sets through the canonical skeleton.
JointMapping map_between(std::string_view from, std::string_view to);

// Canonical 21-joint positions of a frame, through its layout's mapping. Throws hf::core::Error for a
// frame without a layout.
JointPositions canonical_joints(const Frame& frame);

}  // namespace hf::datasets
