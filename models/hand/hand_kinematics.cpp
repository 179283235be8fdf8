#include "models/hand/hand_kinematics.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::hand {

int rig_joint_of_canonical(int c) {
  if (c == datasets::canonical::kWrist) return rig::kWrist;
  const int digit = (c - 1) / 4, level = (c - 1) % 4;
  // Thumb: CMC, MCP, IP, tip are rig levels 0..3. Fingers skip their metacarpal (rig level 0).
  return digit == 0 ? rig::joint(0, level) : rig::joint(digit, level + 1);
}

namespace {
// Signed angle from a to b about `axis`, both projected on the plane normal to it.
double signed_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d pa = a - a.dot(axis) * axis, pb = b - b.dot(axis) * axis;
  return std::atan2(pa.cross(pb).dot(axis), pa.dot(pb));
}
}  // namespace

HandKinematics::HandKinematics(std::shared_ptr<const HandRig> rig) : rig_(std::move(rig)) {
  if (!rig_ || rig_->joints.size() != rig::kJointCount) throw core::Error("hand kinematics needs a loaded 25-joint rig");
  child_.fill(-1);
  flex_dof_.fill(-1);
  abd_dof_.fill(-1);
  for (int j = 0; j < rig::kJointCount; ++j) {
    const RigJoint& jt = rig_->joints[j];
    bind_world_inverse_[j] = jt.bind_world.inverse();
    bind_local_[j] = jt.parent < 0 ? jt.bind_world : rig_->joints[jt.parent].bind_world.inverse() * jt.bind_world;
  }
  for (int d = 0; d < 5; ++d)
    for (int l = 0; l + 1 < rig::level_count(d); ++l) child_[rig::joint(d, l)] = rig::joint(d, l + 1);
  for (int j = 0; j < rig::kJointCount; ++j) {
    bone_dir_local_[j] = Eigen::Vector3d::Zero();
    if (child_[j] >= 0) bone_dir_local_[j] = bind_local_[child_[j]].translation().normalized();
  }
  const auto& dofs = articulation_dofs();
  for (int i = 0; i < kArticulationDofs; ++i) {
    const int j = dofs[i].rig_joint;
    const Eigen::Isometry3d& g = rig_->joints[j].bind_world;
    const Eigen::Vector3d d = (rig_->bind_position_mm(child_[j]) - rig_->bind_position_mm(j)).normalized();
    // WebXR joint frames: +Y is the dorsal normal; made orthogonal to the bone.
    Eigen::Vector3d n = g.linear().col(1);
    n = (n - n.dot(d) * d).normalized();
    const Eigen::Vector3d flex = n.cross(d);  // rotating d about it moves d towards -n (palmar)
    const Eigen::Vector3d axis = dofs[i].kind == DofKind::kFlexion ? flex : n;
    axis_local_[i] = g.linear().transpose() * axis;
    (dofs[i].kind == DofKind::kFlexion ? flex_dof_ : abd_dof_)[j] = i;
    const int p = rig_->joints[j].parent;
    if (p != rig::kWrist) {
      const Eigen::Vector3d dp = (rig_->bind_position_mm(j) - rig_->bind_position_mm(p)).normalized();
      bind_angle_[i] = signed_angle(dp, d, axis);
    }
  }
}

HandPose HandKinematics::rest_pose() const {
  HandPose p;
  p.wrist_position_mm = rig_->bind_position_mm(rig::kWrist);
  for (int i = 0; i < kArticulationDofs; ++i) p.angles_rad[i] = bind_angle_[i];
  return p;
}

Eigen::Vector3d HandKinematics::bind_axis_world(int dof) const {
  return rig_->joints[articulation_dofs()[dof].rig_joint].bind_world.linear() * axis_local_[dof];
}

void HandKinematics::forward(const HandPose& pose, RigTransforms& world) const {
  const double angle = pose.rotation_axis_angle.norm();
  const Eigen::Matrix3d r_global =
      angle > 0 ? Eigen::AngleAxisd(angle, pose.rotation_axis_angle / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Eigen::Affine3d root = Eigen::Affine3d::Identity();
  root.translate(pose.wrist_position_mm);
  root.linear() = r_global * pose.global_scale;
  root.translate(-rig_->bind_position_mm(rig::kWrist));
  world[rig::kWrist] = root * rig_->joints[rig::kWrist].bind_world;
  for (int j = 1; j < rig::kJointCount; ++j) {
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.translation() = bind_local_[j].translation() * pose.bone_length_scale[j];
    local.linear() = bind_local_[j].linear();
    if (abd_dof_[j] >= 0) {
      const int i = abd_dof_[j];
      local.rotate(Eigen::AngleAxisd(pose.angles_rad[i] - bind_angle_[i], axis_local_[i]));
    }
    if (flex_dof_[j] >= 0) {
      const int i = flex_dof_[j];
      local.rotate(Eigen::AngleAxisd(pose.angles_rad[i] - bind_angle_[i], axis_local_[i]));
    }
    world[j] = world[rig_->joints[j].parent] * local;
  }
}

datasets::JointPositions HandKinematics::canonical_joints(const RigTransforms& world) {
  datasets::JointPositions out(datasets::canonical::kCount);
  for (int c = 0; c < datasets::canonical::kCount; ++c) out.set(c, world[rig_joint_of_canonical(c)].translation());
  return out;
}

datasets::JointPositions HandKinematics::canonical_joints(const HandPose& pose) const { return canonical_joints(forward(pose)); }

void HandKinematics::skin_matrices(const HandPose& pose, const RigTransforms& world, RigTransforms& skin) const {
  for (int j = 0; j < rig::kJointCount; ++j) {
    Eigen::Affine3d stretch = Eigen::Affine3d::Identity();
    if (child_[j] >= 0) {
      const Eigen::Vector3d& u = bone_dir_local_[j];
      stretch.linear() += (pose.bone_length_scale[child_[j]] - 1.0) * u * u.transpose();
    }
    skin[j] = world[j] * stretch * bind_world_inverse_[j];
  }
}

void HandKinematics::skin_into(const RigTransforms& skin, float* xyz, int stride) const {
  const SkinnedMesh& m = rig_->mesh;
  const int n = m.vertex_count();
#pragma omp parallel for schedule(static) if (n > 20000)
  for (int v = 0; v < n; ++v) {
    Eigen::Matrix<double, 3, 4> blend = m.weight[v][0] * skin[m.bone[v][0]].matrix().topRows<3>();
    for (int k = 1; k < 4 && m.bone[v][k] >= 0; ++k) blend += m.weight[v][k] * skin[m.bone[v][k]].matrix().topRows<3>();
    const Eigen::Vector3d p = blend.leftCols<3>() * m.vertices_mm.col(v) + blend.col(3);
    float* out = xyz + static_cast<std::ptrdiff_t>(v) * stride;
    out[0] = static_cast<float>(p.x());
    out[1] = static_cast<float>(p.y());
    out[2] = static_cast<float>(p.z());
  }
}

void HandKinematics::skin(const HandPose& pose, Eigen::Matrix3Xd& vertices_mm, Eigen::Matrix3Xd* normals) const {
  RigTransforms world, skin;
  forward(pose, world);
  skin_matrices(pose, world, skin);
  const SkinnedMesh& m = rig_->mesh;
  const int n = m.vertex_count();
  vertices_mm.resize(3, n);
  if (normals) normals->resize(3, n);
#pragma omp parallel for schedule(static) if (n > 20000)
  for (int v = 0; v < n; ++v) {
    Eigen::Matrix<double, 3, 4> blend = m.weight[v][0] * skin[m.bone[v][0]].matrix().topRows<3>();
    for (int k = 1; k < 4 && m.bone[v][k] >= 0; ++k) blend += m.weight[v][k] * skin[m.bone[v][k]].matrix().topRows<3>();
    vertices_mm.col(v) = blend.leftCols<3>() * m.vertices_mm.col(v) + blend.col(3);
    if (normals) normals->col(v) = (blend.leftCols<3>().inverse().transpose() * m.normals.col(v)).normalized();
  }
}

}  // namespace hf::hand
