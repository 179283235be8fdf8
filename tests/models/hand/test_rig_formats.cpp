// The loader reads other rig formats through the same assimp path: the bundled glTF hand is
// exported to Collada with assimp's exporter and loaded back.
#include "models/hand/hand_rig.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <filesystem>
#include <gtest/gtest.h>

namespace hf::hand {

const HandRig& right_rig();

TEST(RigFormats, ColladaExportLoadsToTheSameSkeleton) {
  const std::filesystem::path dae = std::filesystem::temp_directory_path() / "hf_hand_export.dae";
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(default_hand_asset(Handedness::kRight).string(), aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "collada", dae.string()), AI_SUCCESS) << exporter.GetErrorString();
  const HandRig rig = load_hand_rig(dae);
  EXPECT_EQ(rig.side, Handedness::kRight);
  EXPECT_EQ(rig.hand_triangle_count, 2314);
  for (int j = 0; j < rig::kJointCount; ++j)
    EXPECT_LE((rig.bind_position_mm(j) - right_rig().bind_position_mm(j)).norm(), 1e-3) << rig.joints[j].name;
  // Collada stores one vertex per triangle corner: compare the hand's extent instead of indices.
  const Eigen::Matrix3Xd a = rig.mesh.vertices_mm.leftCols(rig.hand_vertex_count);
  const Eigen::Matrix3Xd b = right_rig().mesh.vertices_mm.leftCols(right_rig().hand_vertex_count);
  EXPECT_LE((a.rowwise().minCoeff() - b.rowwise().minCoeff()).norm(), 1e-3);
  EXPECT_LE((a.rowwise().maxCoeff() - b.rowwise().maxCoeff()).norm(), 1e-3);
  std::filesystem::remove(dae);
}

}  // namespace hf::hand
