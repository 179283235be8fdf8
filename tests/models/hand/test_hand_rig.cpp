#include "datasets/core/error.hpp"

#include "models/hand/capsule_body.hpp"
#include "models/hand/hand_kinematics.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::hand {

namespace fs = std::filesystem;

// The default asset is installed by scripts/setup; these tests need it.
const HandRig& right_rig() {
  static const HandRig rig = load_default_hand_rig(Handedness::kRight);
  return rig;
}

TEST(HandRig, LoadsTheWebXrGenericHand) {
  const HandRig& rig = right_rig();
  EXPECT_EQ(rig.hand_vertex_count, 1360);
  EXPECT_EQ(rig.hand_triangle_count, 2314);
  EXPECT_EQ(rig.side, Handedness::kRight);
  EXPECT_GT(rig.mesh.vertex_count(), rig.hand_vertex_count);  // the forearm was added
  ASSERT_EQ(rig.joints.size(), 25u);
  EXPECT_EQ(rig.joints[0].name, "wrist");
  // Known bind translation of the wrist node in right.glb, metres -> mm.
  EXPECT_NEAR(rig.bind_position_mm(0).x(), 39.12608325481415, 1e-4);
  EXPECT_NEAR(rig.bind_position_mm(0).y(), 55.7754710316658, 1e-4);
  EXPECT_NEAR(rig.bind_position_mm(0).z(), 9.157166816294193, 1e-4);
  // The POSITION accessor's bounds in the file (metres) bound the hand's rest vertices.
  const Eigen::Matrix3Xd hand = rig.mesh.vertices_mm.leftCols(rig.hand_vertex_count);
  EXPECT_NEAR(hand.row(0).minCoeff(), -18.640432506799698, 1e-3);
  EXPECT_NEAR(hand.row(1).minCoeff(), -133.90782475471497, 1e-3);
  EXPECT_NEAR(hand.row(2).maxCoeff(), 67.43864715099335, 1e-3);
}

TEST(HandRig, KinematicTreeFromNames) {
  const HandRig& rig = right_rig();
  EXPECT_EQ(rig.joints[rig::joint(0, 0)].parent, rig::kWrist);                 // thumb metacarpal
  EXPECT_EQ(rig.joints[rig::tip(0)].parent, rig::joint(0, 2));                 // thumb tip <- distal
  EXPECT_EQ(rig.joints[rig::joint(1, 0)].parent, rig::kWrist);                 // index metacarpal
  EXPECT_EQ(rig.joints[rig::tip(4)].parent, rig::joint(4, 3));                 // pinky tip <- distal
  EXPECT_EQ(rig.joints[rig::joint(2, 2)].name, "middle-finger-phalanx-intermediate");
}

TEST(HandRig, LeftHandIsLeft) {
  const HandRig left = load_default_hand_rig(Handedness::kLeft);
  EXPECT_EQ(left.side, Handedness::kLeft);
  EXPECT_EQ(left.hand_vertex_count, 1360);
}

TEST(HandRig, EveryPartHasTriangles) {
  const HandRig& rig = right_rig();
  std::array<int, 18> count{};
  for (std::uint8_t p : rig.mesh.triangle_part) ++count.at(p);
  for (int p = 0; p < datasets::kLabelledPartCount; ++p) EXPECT_GT(count[p], 0) << datasets::part_name(static_cast<std::uint8_t>(p));
  EXPECT_EQ(count[datasets::kBackgroundLabel], 0);
  for (int t = rig.hand_triangle_count; t < rig.mesh.triangle_count(); ++t)
    ASSERT_EQ(rig.mesh.triangle_part[t], datasets::part_id(datasets::HandPart::kForearm));
}

TEST(HandRig, SkinWeightsAreNormalised) {
  const SkinnedMesh& m = right_rig().mesh;
  for (int v = 0; v < m.vertex_count(); ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k)
      if (m.bone[v][k] >= 0) sum += m.weight[v][k];
    ASSERT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(HandRig, MissingFileNamesIt) {
  try {
    load_hand_rig("/nonexistent/hand.glb");
    FAIL();
  } catch (const core::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/hand.glb"), std::string::npos);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(HandRig, CorruptFileNamesIt) {
  const fs::path path = fs::temp_directory_path() / "hf_corrupt_hand.glb";
  std::ofstream(path, std::ios::binary) << "glTF\x02garbage that is not a glb";
  try {
    load_hand_rig(path);
    FAIL();
  } catch (const core::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.string()), std::string::npos);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  fs::remove(path);
}

TEST(HandRig, MissingDefaultAssetSaysRunSetup) {
  const char* old = std::getenv("HANDFORGE_ASSET_DIR");
  const std::string saved = old ? old : "";
  setenv("HANDFORGE_ASSET_DIR", "/nonexistent-asset-dir", 1);
  try {
    load_default_hand_rig();
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("scripts/setup"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("/nonexistent-asset-dir"), std::string::npos);
  }
  if (old) setenv("HANDFORGE_ASSET_DIR", saved.c_str(), 1);
  else unsetenv("HANDFORGE_ASSET_DIR");
}

TEST(CapsuleModel, SixteenBodiesWithPlausibleRadii) {
  const HandKinematics kin(std::make_shared<HandRig>(right_rig()));
  const CapsuleHandModel model = build_capsule_model(kin);
  for (const Capsule& c : model.capsules) {
    EXPECT_GT(c.radius_a_mm, 3.0) << datasets::part_name(datasets::part_id(c.part));
    EXPECT_LT(c.radius_a_mm, 22.0) << datasets::part_name(datasets::part_id(c.part));  // the thumb base holds the thenar muscle
    EXPECT_GT(c.b_local_mm.norm(), 10.0);
  }
  // Distal segments are thinner than proximal ones along the index finger.
  EXPECT_LT(model.capsules[5].radius_a_mm, model.capsules[3].radius_a_mm);
  EXPECT_GT(model.palm.half_extent_mm.minCoeff(), 5.0);
  const auto posed = model.posed(kin.forward(kin.rest_pose()));
  EXPECT_NEAR((posed[3].a_mm - right_rig().bind_position_mm(rig::joint(1, 1))).norm(), 0.0, 1e-9);
}

}  // namespace hf::hand
