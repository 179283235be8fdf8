#include "labeling/fingertip_scenes/synthetic_hand.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hf::labeling {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Rotation about the camera's optical axis (in-image roll), fingers along -y at roll 0.
Eigen::Matrix3d roll(double deg) { return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
}  // namespace

SyntheticHand add_synthetic_hand(DepthScene scene, const SyntheticHandPose& pose) {
  const double s = pose.scale;
  const Eigen::Matrix3d r = roll(pose.roll_deg);
  const Eigen::Vector3d c = pose.palm_center_mm;
  auto at = [&](double x, double y, double dz) { return Eigen::Vector3d(c + r * Eigen::Vector3d(x * s, y * s, 0) + Eigen::Vector3d(0, 0, dz)); };
  SyntheticHand hand{scene, {}, Eigen::Vector3d::Zero(), 0};
  const Eigen::Vector3d palm_radii(42 * s, 48 * s, 14 * s);
  hand.scene.add_ellipsoid(c, r, palm_radii);
  hand.palm_center_mm = c - Eigen::Vector3d(0, 0, palm_radii.z());
  hand.palm_front_z_mm = c.z() - palm_radii.z();
  // Fingers: base (x, y) on the palm in mm, direction in deg from "up", length, radius.
  struct Finger { double x, y, dir_deg, length, radius; };
  const std::array<Finger, 5> fingers{{{-40, 10, -55, 62, 9.5},    // thumb
                                       {-27, -42, -8, 78, 8.5},    // index
                                       {-7, -46, 0, 86, 8.5},      // middle
                                       {13, -44, 8, 80, 8.0},      // ring
                                       {31, -36, 18, 64, 7.5}}};   // pinky
  for (int f = 0; f < 5; ++f) {
    const Finger& g = fingers[f];
    const Eigen::Vector3d base = at(g.x, g.y, -4);
    const double a = g.dir_deg * kDeg;
    const Eigen::Vector3d dir = r * Eigen::Vector3d(std::sin(a), -std::cos(a), 0);
    if (pose.extended[f]) {
      const Eigen::Vector3d tip = base + dir * (g.length * s);
      hand.scene.add_capsule(base, tip, g.radius * s);
      hand.extended_tips_mm.push_back(tip);
    } else {
      // Folded onto the palm: a short capsule in front of the palm, pointing back to the wrist.
      const Eigen::Vector3d knuckle = base - dir * (6 * s) + Eigen::Vector3d(0, 0, -8 * s);
      hand.scene.add_capsule(knuckle, knuckle - dir * (30 * s) + Eigen::Vector3d(0, 0, -6 * s), g.radius * s);
    }
  }
  // Forearm: from the wrist down and towards the camera, well past the bottom edge.
  const Eigen::Vector3d wrist = at(0, 52, 0);
  const Eigen::Vector3d elbow = wrist + r * Eigen::Vector3d(0, 320 * s, 0) + Eigen::Vector3d(0, 0, -90);
  hand.scene.add_capsule(wrist, elbow, 27 * s);
  return hand;
}

SyntheticHand make_synthetic_hand(const datasets::Camera& camera, const SyntheticHandPose& pose) {
  return add_synthetic_hand(DepthScene(camera), pose);
}

SyntheticHandPose random_hand_pose(core::FrameRandomStream& rng) {
  SyntheticHandPose p;
  p.palm_center_mm = {rng.uniform(-50, 50), rng.uniform(-50, 0), rng.uniform(380, 600)};
  p.roll_deg = rng.uniform(-30, 30);
  p.scale = rng.uniform(0.9, 1.1);
  for (int f = 0; f < 5; ++f) p.extended[f] = rng.uniform(0, 1) < 0.7;
  return p;
}

DepthScene make_distractor_scene(const datasets::Camera& camera, core::FrameRandomStream& rng, std::string* kind) {
  DepthScene scene(camera);
  const int k = rng.integer(0, 4);
  const double z = rng.uniform(380, 600), x = rng.uniform(-60, 60);
  switch (k) {
    case 0: {  // forearm only, ending in a rounded stump (a fist seen edge-on is not a hand model)
      // Draws in named locals: the order in which a call's arguments are evaluated is unspecified.
      const double y0 = rng.uniform(-40, 20), dx = rng.uniform(-30, 30), radius = rng.uniform(25, 32);
      scene.add_capsule({x, y0, z}, {x + dx, 300, z - 90}, radius);
      break;
    }
    case 1: {  // box standing on the bottom edge
      const double half = rng.uniform(40, 70);
      scene.add_box({x - half, rng.uniform(-30, 10), z}, {x + half, 400, z + 2 * half});
      break;
    }
    case 2: {  // ball on a stick
      const double y0 = rng.uniform(-40, 0), radius = rng.uniform(40, 55);
      scene.add_sphere({x, y0, z}, radius);
      scene.add_capsule({x, 0, z}, {x, 400, z - 60}, 12);
      break;
    }
    case 3: {  // a strip left of a removed plane: thin slab from the bottom
      const double half = rng.uniform(50, 80);
      scene.add_box({x - half, rng.uniform(-60, -10), z}, {x + half, 400, z + 8});
      break;
    }
    default: {  // a mug-like cylinder: a stack of spheres is too round, use a column of capsules
      const double rad = rng.uniform(35, 50);
      for (double dx = -rad * 0.5; dx <= rad * 0.5; dx += rad * 0.25)
        scene.add_capsule({x + dx, rng.uniform(-20, 0), z}, {x + dx, 400, z}, rad * 0.6);
      break;
    }
  }
  static const char* names[] = {"forearm", "box", "ball-on-stick", "plane-strip", "cylinder"};
  if (kind) *kind = names[k];
  return scene;
}

std::vector<std::string> held_object_kinds() { return {"cylinder", "box", "second-hand", "forearm"}; }

HeldObjectScene make_held_object_scene(const datasets::Camera& camera, core::FrameRandomStream& rng, bool with_hand) {
  HeldObjectScene out{DepthScene(camera), "", false, Eigen::Vector3d::Zero()};
  // Draws in named locals, in a fixed order (argument evaluation order is unspecified).
  const int k = rng.integer(0, 3);
  const double side = rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0;  // the object's side; the hand takes the other
  const double hand_z = rng.uniform(380, 520);
  const double object_z = with_hand ? hand_z + rng.uniform(-30, 150) : rng.uniform(380, 600);
  const double object_x = with_hand ? side * rng.uniform(110, 150) : rng.uniform(-60, 60);
  out.object_kind = held_object_kinds()[static_cast<std::size_t>(k)];
  switch (k) {
    case 0: {  // cylinder: a column of capsules, as the mug of make_distractor_scene
      const double rad = rng.uniform(30, 45), top = rng.uniform(-30, 20);
      for (double dx = -rad * 0.5; dx <= rad * 0.5 + 1e-9; dx += rad * 0.25)
        out.scene.add_capsule({object_x + dx, top, object_z}, {object_x + dx, 400, object_z}, rad * 0.6);
      break;
    }
    case 1: {  // upright box (phone held on edge, a book)
      const double half_w = rng.uniform(30, 60), depth = rng.uniform(10, 60), top = rng.uniform(-60, 0);
      out.scene.add_box({object_x - half_w, top, object_z}, {object_x + half_w, 400, object_z + depth});
      break;
    }
    case 2: {  // the other hand from the side edge, cut by it
      SyntheticHandPose other = random_hand_pose(rng);
      const double roll = rng.uniform(40, 60);
      other.roll_deg = -side * roll;  // fingers point inwards, the forearm leaves through the bottom corner
      other.palm_center_mm = {object_x + side * 40, rng.uniform(70, 110), object_z};
      out.scene = add_synthetic_hand(std::move(out.scene), other).scene;
      break;
    }
    default: {  // bare forearm ending in a stump
      const double top = rng.uniform(-40, 20), dx = rng.uniform(-30, 30), radius = rng.uniform(25, 32);
      out.scene.add_capsule({object_x, top, object_z}, {object_x + dx, 300, object_z - 90}, radius);
      break;
    }
  }
  if (with_hand) {
    SyntheticHandPose pose = random_hand_pose(rng);
    pose.palm_center_mm = {-side * rng.uniform(40, 70), pose.palm_center_mm.y(), hand_z};
    pose.roll_deg = side * rng.uniform(0, 20);  // leaning away from the object
    SyntheticHand hand = add_synthetic_hand(std::move(out.scene), pose);
    out.scene = std::move(hand.scene);
    out.has_hand = true;
    out.hand_palm_center_mm = hand.palm_center_mm;
  }
  return out;
}

std::vector<std::string> benchmark_configurations() { return {"hand", "hand+clutter", "hand+clutter+plane"}; }

datasets::DepthImage make_benchmark_scene(const datasets::Camera& camera, const std::string& configuration, core::FrameRandomStream& rng) {
  if (configuration != "hand" && configuration != "hand+clutter" && configuration != "hand+clutter+plane")
    throw core::Error(fmt::format("unknown benchmark configuration '{}' (known: hand, hand+clutter, hand+clutter+plane)",
                            configuration));
  SyntheticHandPose pose = random_hand_pose(rng);
  pose.extended = {true, true, true, true, true};
  DepthScene scene(camera);
  if (configuration != "hand") {
    // Clutter away from the hand: objects in the upper corners and behind.
    for (int i = 0; i < 4; ++i) {
      const double side = i % 2 ? 1 : -1;
      const double x = side * rng.uniform(160, 260), y = rng.uniform(-200, -60), z = rng.uniform(650, 900);
      if (i < 2)
        scene.add_box({x - 40, y - 40, z}, {x + 40, y + 40, z + 80});
      else
        scene.add_sphere({x, y + 120, z}, rng.uniform(30, 60));
    }
  }
  if (configuration == "hand+clutter+plane") {
    // A wall the back of the hand rests on: the palm's back surface touches it.
    scene.add_plane({0, 0, pose.palm_center_mm.z() + 14 * pose.scale}, {0.0, 0.0, -1.0});
  }
  return add_synthetic_hand(scene, pose).scene.render();
}

}  // namespace hf::labeling
