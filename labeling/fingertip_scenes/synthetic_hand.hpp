#pragma once
// Hand-like and non-hand blobs built from DepthScene primitives, with their known answers: a palm
// ellipsoid, five finger capsules (each extended or folded onto the palm), a forearm capsule that
// leaves the frame at the bottom edge (the egocentric view). Also the benchmark's three scene
// configurations and the classifier's non-hand distractors.
#include "datasets/core/random_stream.hpp"
#include "labeling/fingertip_scenes/synthetic_scene.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hf::labeling {

struct SyntheticHandPose {
  Eigen::Vector3d palm_center_mm{0, -20, 450};
  double roll_deg = 0;              // in-image rotation of the hand (0: fingers up)
  std::array<bool, 5> extended{true, true, true, true, true};  // thumb, index, middle, ring, pinky
  double scale = 1.0;               // hand size
};

struct SyntheticHand {
  DepthScene scene;
  std::vector<Eigen::Vector3d> extended_tips_mm;  // centre of each extended finger's tip sphere (the capsule end),
                                                  // where CVAR's joint.txt puts a fingertip
  Eigen::Vector3d palm_center_mm;                 // centre of the palm's front surface
  double palm_front_z_mm = 0;
};

// Adds the hand to a fresh scene with the given camera.
SyntheticHand make_synthetic_hand(const datasets::Camera& camera, const SyntheticHandPose& pose);
// Adds a hand to an existing scene (for clutter and planes), returning the tips.
SyntheticHand add_synthetic_hand(DepthScene scene, const SyntheticHandPose& pose);

// A random plausible pose (extended fingers, roll, depth, scale) from `rng`.
SyntheticHandPose random_hand_pose(core::FrameRandomStream& rng);

// Non-hand blobs that reach the bottom edge: 0 forearm only, 1 box, 2 ball on a stick, 3 plane
// strip (a remnant of a removed table), 4 mug-like cylinder; kind chosen from `rng`.
DepthScene make_distractor_scene(const datasets::Camera& camera, core::FrameRandomStream& rng, std::string* kind = nullptr);

// What AR-glasses users hold or meet, reaching the bottom edge as the hand does (the classifier's
// harder negatives and the hand choice's tests): "cylinder" (mug, bottle: a column of capsules),
// "box" (phone, book: upright, slightly turned), "second-hand" (the other hand, low in a bottom
// corner and cut by the frame, farther than the user's), "forearm" (a bare forearm ending in a stump).
// With `with_hand` the user's hand (random_hand_pose, moved to one side) is added beside the object,
// both on the bottom edge.
struct HeldObjectScene {
  DepthScene scene;
  std::string object_kind;
  bool has_hand = false;
  Eigen::Vector3d hand_palm_center_mm = Eigen::Vector3d::Zero();  // front of the palm, when has_hand
};
std::vector<std::string> held_object_kinds();
HeldObjectScene make_held_object_scene(const datasets::Camera& camera, core::FrameRandomStream& rng, bool with_hand);

// The speed benchmark's configurations (the paper's Table 2): "hand", "hand+clutter",
// "hand+clutter+plane" (the hand's fingertips resting on a table).
std::vector<std::string> benchmark_configurations();
datasets::DepthImage make_benchmark_scene(const datasets::Camera& camera, const std::string& configuration, core::FrameRandomStream& rng);

}  // namespace hf::labeling
