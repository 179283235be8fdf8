#pragma once
// A rigged hand mesh in millimetres: the joints of its skeleton with their bind pose, the mesh with
// per-vertex skin weights, and a part label per triangle.
//
// Joints follow the WebXR hand joint names ("wrist", "thumb-metacarpal", "index-finger-phalanx-
// proximal", ... "pinky-finger-tip"): 25 joints, wrist first. Files may store them flat (the bundled
// asset does); the kinematic tree is always built from the names and verified.
#include "datasets/hand_parts.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hf::hand {

enum class Handedness { kLeft, kRight };

// Rig joint indices in the fixed order of the WebXR hand: wrist, thumb (metacarpal, proximal,
// distal, tip), then index, middle, ring, pinky (metacarpal, proximal, intermediate, distal, tip).
namespace rig {
inline constexpr int kJointCount = 25;
inline constexpr int kWrist = 0;
// digit 0 thumb .. 4 pinky; level 0 metacarpal .. last = tip (thumb has 4 levels, fingers 5).
constexpr int joint(int digit, int level) { return digit == 0 ? 1 + level : 5 + 5 * (digit - 1) + level; }
constexpr int level_count(int digit) { return digit == 0 ? 4 : 5; }
constexpr int tip(int digit) { return joint(digit, level_count(digit) - 1); }
extern const std::array<const char*, kJointCount> kJointNames;
}  // namespace rig

struct RigJoint {
  std::string name;
  int parent = -1;
  Eigen::Isometry3d bind_world = Eigen::Isometry3d::Identity();  // joint frame at bind, mm
};

struct SkinnedMesh {
  Eigen::Matrix3Xd vertices_mm;   // rest (bind) positions
  Eigen::Matrix3Xd normals;       // rest unit normals
  Eigen::Matrix3Xi triangles;     // vertex indices, counter-clockwise seen from outside
  std::vector<std::array<int, 4>> bone;      // rig joint per influence (-1 unused)
  std::vector<std::array<double, 4>> weight; // weights, summing to 1 per vertex (double: a float sum error of 1e-7 moves a far hand by 1e-5 mm)
  std::vector<std::uint8_t> triangle_part;   // HandPart id per triangle
  int vertex_count() const { return static_cast<int>(vertices_mm.cols()); }
  int triangle_count() const { return static_cast<int>(triangles.cols()); }
};

struct HandRig {
  Handedness side = Handedness::kRight;
  std::filesystem::path source;
  std::vector<RigJoint> joints;  // rig::kJointCount, in rig order
  SkinnedMesh mesh;
  int hand_vertex_count = 0;    // vertices of the asset; the forearm's (if added) follow them
  int hand_triangle_count = 0;

  Eigen::Vector3d bind_position_mm(int joint) const { return joints.at(joint).bind_world.translation(); }
};

struct RigLoadOptions {
  double millimetres_per_unit = 1000.0;  // glTF stores metres
  bool add_forearm = true;
  struct Forearm {
    double length_mm = 250.0;        // from the wrist joint towards the elbow
    double overlap_mm = 15.0;        // how far the tube reaches back into the hand
    double wrist_width_mm = 0.0;     // 0: 0.95 x the index-to-pinky MCP distance
    double wrist_thickness_mm = 0.0; // 0: 0.65 x the wrist width
    double taper = 1.2;              // cross-section scale at the elbow end relative to the wrist
    int ring_segments = 24, length_segments = 10;
  } forearm;
};

// Loads a rigged hand with assimp (glTF/GLB; FBX and Collada through the same path). Throws
// hf::core::Error with one line naming the file when it is missing, unreadable, or not a hand rig.
HandRig load_hand_rig(const std::filesystem::path& path, const RigLoadOptions& options = {});

// The bundled WebXR generic-hand asset: $HANDFORGE_ASSET_DIR or the folder scripts/setup fills.
std::filesystem::path default_hand_asset(Handedness side);
// load_hand_rig(default_hand_asset(side)); a missing file says to run scripts/setup.
HandRig load_default_hand_rig(Handedness side = Handedness::kRight, const RigLoadOptions& options = {});

// Part of a rig joint's bone (the bone from the joint to its child).
datasets::HandPart part_of_rig_joint(int joint);

}  // namespace hf::hand
