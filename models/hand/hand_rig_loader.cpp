// assimp -> HandRig. The only file that includes assimp.
#include "models/hand/hand_rig.hpp"

#include "datasets/core/error.hpp"
#include "models/hand/forearm_mesh.hpp"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cstdlib>
#include <fmt/format.h>
#include <map>

#ifndef HANDFORGE_ASSET_DIR
#define HANDFORGE_ASSET_DIR ""
#endif

namespace hf::hand {

namespace rig {
const std::array<const char*, kJointCount> kJointNames = {
    "wrist",
    "thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip",
    "index-finger-metacarpal", "index-finger-phalanx-proximal", "index-finger-phalanx-intermediate",
    "index-finger-phalanx-distal", "index-finger-tip",
    "middle-finger-metacarpal", "middle-finger-phalanx-proximal", "middle-finger-phalanx-intermediate",
    "middle-finger-phalanx-distal", "middle-finger-tip",
    "ring-finger-metacarpal", "ring-finger-phalanx-proximal", "ring-finger-phalanx-intermediate",
    "ring-finger-phalanx-distal", "ring-finger-tip",
    "pinky-finger-metacarpal", "pinky-finger-phalanx-proximal", "pinky-finger-phalanx-intermediate",
    "pinky-finger-phalanx-distal", "pinky-finger-tip"};
}  // namespace rig

datasets::HandPart part_of_rig_joint(int joint) {
  if (joint == rig::kWrist) return datasets::HandPart::kPalm;
  const int digit = joint <= 4 ? 0 : 1 + (joint - 5) / 5;
  const int level = digit == 0 ? joint - 1 : (joint - 5) % 5;
  if (digit == 0) return datasets::digit_part(0, std::min(level, 2));  // metacarpal, proximal, distal(+tip)
  if (level == 0) return datasets::HandPart::kPalm;                    // finger metacarpals lie in the palm
  return datasets::digit_part(digit, std::min(level - 1, 2));          // proximal, intermediate, distal(+tip)
}

namespace {

// "Armature|index_finger_phalanx_proximal" -> "index-finger-phalanx-proximal".
std::string normalise_joint_name(std::string name) {
  if (const auto cut = name.find_last_of("|:"); cut != std::string::npos) name = name.substr(cut + 1);
  for (char& c : name) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

Eigen::Matrix4d global_transform(const aiNode* node) {
  Eigen::Matrix4d g = Eigen::Matrix4d::Identity();
  for (const aiNode* n = node; n; n = n->mParent) g = to_eigen(n->mTransformation) * g;
  return g;
}

// Parent of each rig joint from the names alone: a digit's bones chain from the metacarpal to the
// tip, and every metacarpal hangs from the wrist.
int rig_parent(int j) {
  if (j == rig::kWrist) return -1;
  for (int d = 0; d < 5; ++d)
    for (int l = 0; l < rig::level_count(d); ++l)
      if (rig::joint(d, l) == j) return l == 0 ? rig::kWrist : rig::joint(d, l - 1);
  return -1;
}

Eigen::Isometry3d to_isometry(const Eigen::Matrix4d& m, double mm_per_unit, const std::string& where) {
  Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double s = std::cbrt(r.determinant());
  if (!(s > 0)) throw core::Error(fmt::format("{}: degenerate joint transform", where));
  r /= s;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = svd.matrixU() * svd.matrixV().transpose();
  iso.translation() = m.topRightCorner<3, 1>() * mm_per_unit;
  return iso;
}

void verify_tree(const HandRig& rig, const std::string& where) {
  for (int j = 1; j < rig::kJointCount; ++j) {
    const double len = (rig.bind_position_mm(j) - rig.bind_position_mm(rig.joints[j].parent)).norm();
    if (!(len > 1.0 && len < 150.0))
      throw core::Error(fmt::format("{}: bone {} -> {} is {:.2f} mm long; not a hand rig in the expected units", where,
                              rig.joints[rig.joints[j].parent].name, rig.joints[j].name, len));
  }
  // Along each finger the chain must not fold back on itself at bind.
  for (int d = 0; d < 5; ++d)
    for (int l = 1; l + 1 < rig::level_count(d); ++l) {
      const int a = rig::joint(d, l - 1), b = rig::joint(d, l), c = rig::joint(d, l + 1);
      const Eigen::Vector3d u = (rig.bind_position_mm(b) - rig.bind_position_mm(a)).normalized();
      const Eigen::Vector3d v = (rig.bind_position_mm(c) - rig.bind_position_mm(b)).normalized();
      if (u.dot(v) < 0.0)
        throw core::Error(fmt::format("{}: joint '{}' bends back by more than 90 degrees at bind", where, rig.joints[b].name));
    }
}

}  // namespace

HandRig load_hand_rig(const std::filesystem::path& path, const RigLoadOptions& options) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) throw core::Error(fmt::format("{}: no such mesh file", where));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_LimitBoneWeights);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw core::Error(fmt::format("{}: cannot read mesh ({})", where, importer.GetErrorString()));

  const aiMesh* mesh = nullptr;
  const aiNode* mesh_node = nullptr;
  // The skinned mesh: the one with the most bones, and the node that instances it.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    if (scene->mMeshes[m]->HasBones() && (!mesh || scene->mMeshes[m]->mNumBones > mesh->mNumBones))
      mesh = scene->mMeshes[m];
  if (!mesh) throw core::Error(fmt::format("{}: no skinned mesh (a rigged hand needs bones)", where));
  std::vector<const aiNode*> stack = {scene->mRootNode};
  while (!stack.empty() && !mesh_node) {
    const aiNode* n = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < n->mNumMeshes; ++i)
      if (scene->mMeshes[n->mMeshes[i]] == mesh) mesh_node = n;
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
  }

  HandRig rig;
  rig.source = path;
  rig.joints.resize(rig::kJointCount);
  const double mm = options.millimetres_per_unit;
  std::map<std::string, int> index_of;
  for (int j = 0; j < rig::kJointCount; ++j) index_of[rig::kJointNames[j]] = j;
  std::vector<bool> found(rig::kJointCount, false);
  stack = {scene->mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
    const auto it = index_of.find(normalise_joint_name(n->mName.C_Str()));
    if (it == index_of.end()) continue;
    if (found[it->second]) throw core::Error(fmt::format("{}: joint '{}' appears twice", where, it->first));
    found[it->second] = true;
    rig.joints[it->second].name = it->first;
    rig.joints[it->second].bind_world = to_isometry(global_transform(n), mm, where);
  }
  for (int j = 0; j < rig::kJointCount; ++j) {
    if (!found[j]) throw core::Error(fmt::format("{}: hand joint '{}' not found in the node tree", where, rig::kJointNames[j]));
    rig.joints[j].parent = rig_parent(j);
  }
  // Decide the side from the geometry: seen from the back of a right hand (dorsal normal towards
  // the viewer, fingers up) the index lies left of the pinky, so (index - wrist) x (pinky - wrist)
  // points away from the viewer, against the dorsal normal.
  {
    const Eigen::Vector3d w = rig.bind_position_mm(rig::kWrist);
    const Eigen::Vector3d to_index = rig.bind_position_mm(rig::joint(1, 1)) - w;
    const Eigen::Vector3d to_pinky = rig.bind_position_mm(rig::joint(4, 1)) - w;
    const Eigen::Vector3d dorsal = rig.joints[rig::kWrist].bind_world.linear().col(1);  // WebXR: +Y dorsal
    rig.side = to_index.cross(to_pinky).dot(dorsal) < 0 ? Handedness::kRight : Handedness::kLeft;
  }
  verify_tree(rig, where);

  // Rest vertices: the mesh as the file's skin binds it (sum_j w_j G_j IB_j v), then in mm.
  const Eigen::Matrix4d mesh_global = mesh_node ? global_transform(mesh_node) : Eigen::Matrix4d::Identity();
  const int nv = static_cast<int>(mesh->mNumVertices);
  std::vector<std::vector<std::pair<int, float>>> influences(nv);
  std::vector<Eigen::Matrix4d> bind_skin(rig::kJointCount, Eigen::Matrix4d::Zero());
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    const auto it = index_of.find(normalise_joint_name(bone->mName.C_Str()));
    if (it == index_of.end()) throw core::Error(fmt::format("{}: bone '{}' is not a hand joint", where, bone->mName.C_Str()));
    const aiNode* node = scene->mRootNode->FindNode(bone->mName);
    bind_skin[it->second] = (node ? global_transform(node) : Eigen::Matrix4d::Identity()) * to_eigen(bone->mOffsetMatrix);
    for (unsigned k = 0; k < bone->mNumWeights; ++k) {
      const aiVertexWeight& vw = bone->mWeights[k];
      if (vw.mWeight > 0.0f && vw.mVertexId < static_cast<unsigned>(nv))
        influences[vw.mVertexId].emplace_back(it->second, vw.mWeight);
    }
  }
  SkinnedMesh& out = rig.mesh;
  out.vertices_mm.resize(3, nv);
  out.normals.resize(3, nv);
  out.bone.assign(nv, {-1, -1, -1, -1});
  out.weight.assign(nv, {0, 0, 0, 0});
  for (int v = 0; v < nv; ++v) {
    auto& inf = influences[v];
    if (inf.empty()) throw core::Error(fmt::format("{}: vertex {} has no skin weight", where, v));
    std::sort(inf.begin(), inf.end(), [](auto& a, auto& b) { return a.second > b.second; });
    if (inf.size() > 4) inf.resize(4);
    double total = 0;
    for (auto& [j, w] : inf) total += w;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (std::size_t k = 0; k < inf.size(); ++k) {
      out.bone[v][k] = inf[k].first;
      out.weight[v][k] = inf[k].second / total;
      m += out.weight[v][k] * bind_skin[inf[k].first];
    }
    if (m.isZero()) m = mesh_global;
    const aiVector3D& p = mesh->mVertices[v];
    const Eigen::Vector4d q = m * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
    out.vertices_mm.col(v) = q.head<3>() * mm;
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    if (mesh->HasNormals()) n = Eigen::Vector3d(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
    out.normals.col(v) = (m.topLeftCorner<3, 3>().inverse().transpose() * n).normalized();
  }
  out.triangles.resize(3, mesh->mNumFaces);
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) throw core::Error(fmt::format("{}: face {} is not a triangle", where, f));
    out.triangles.col(f) << face.mIndices[0], face.mIndices[1], face.mIndices[2];
  }
  // Triangle part: the part with the largest summed skin weight over the triangle's vertices.
  out.triangle_part.resize(mesh->mNumFaces);
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    std::array<double, datasets::kHandPartCount> score{};
    for (int c = 0; c < 3; ++c) {
      const int v = out.triangles(c, f);
      for (int k = 0; k < 4; ++k)
        if (out.bone[v][k] >= 0) score[datasets::part_id(part_of_rig_joint(out.bone[v][k]))] += out.weight[v][k];
    }
    out.triangle_part[f] = static_cast<std::uint8_t>(std::max_element(score.begin(), score.end()) - score.begin());
  }
  rig.hand_vertex_count = out.vertex_count();
  rig.hand_triangle_count = out.triangle_count();
  if (options.add_forearm) append_forearm(rig, options.forearm);
  return rig;
}

std::filesystem::path default_hand_asset(Handedness side) {
  const char* env = std::getenv("HANDFORGE_ASSET_DIR");
  const std::filesystem::path dir = env && *env ? std::filesystem::path(env) : std::filesystem::path(HANDFORGE_ASSET_DIR);
  return dir / "generic-hand" / (side == Handedness::kRight ? "right.glb" : "left.glb");
}

HandRig load_default_hand_rig(Handedness side, const RigLoadOptions& options) {
  const std::filesystem::path path = default_hand_asset(side);
  if (!std::filesystem::exists(path))
    throw core::Error(fmt::format("{}: hand asset not found; run scripts/setup to fetch it (or set HANDFORGE_ASSET_DIR)",
                            path.string()));
  return load_hand_rig(path, options);
}

}  // namespace hf::hand
