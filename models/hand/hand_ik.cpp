#include "models/hand/hand_ik.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hf::hand {

namespace {
constexpr int kParams = kPoseDofs;  // 3 translation + 3 rotation increment + 20 angles
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d rotation_of(const HandPose& p) {
  const double a = p.rotation_axis_angle.norm();
  return a > 0 ? Eigen::AngleAxisd(a, p.rotation_axis_angle / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

void set_rotation(HandPose& p, const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  p.rotation_axis_angle = aa.angle() * aa.axis();
}

// The pose moved by parameter increment `delta`.
HandPose step(const HandPose& p, const Eigen::Matrix<double, kParams, 1>& delta, const JointLimits& limits) {
  HandPose q = p;
  q.wrist_position_mm += delta.head<3>();
  const Eigen::Vector3d w = delta.segment<3>(3);
  if (w.norm() > 0) set_rotation(q, Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * rotation_of(p));
  for (int i = 0; i < kArticulationDofs; ++i) q.angles_rad[i] += delta[kGlobalDofs + i];
  limits.clamp(q);
  return q;
}

bool is_palm_joint(int c) {
  return c == datasets::canonical::kWrist || c == datasets::canonical::finger_joint(0, 0) || c == datasets::canonical::kIndexMcp ||
         c == datasets::canonical::kMiddleMcp || c == datasets::canonical::kRingMcp || c == datasets::canonical::kPinkyMcp;
}
}  // namespace

HandIk::HandIk(std::shared_ptr<const HandKinematics> kinematics, JointLimits limits, HandIkSettings settings)
    : kinematics_(std::move(kinematics)), limits_(limits), settings_(settings) {
  if (settings_.max_iterations < 0 || settings_.scale_min <= 0 || settings_.scale_max < settings_.scale_min)
    throw core::Error("hand IK: max_iterations must be >= 0 and 0 < scale_min <= scale_max");
}

HandIkResult HandIk::fit(const datasets::JointPositions& targets) const {
  if (targets.size() != datasets::canonical::kCount)
    throw core::Error(fmt::format("hand IK: {} target joints, the canonical layout has {}", targets.size(), datasets::canonical::kCount));
  const HandKinematics& k = *kinematics_;
  HandPose pose = k.rest_pose();
  limits_.clamp(pose);
  const datasets::JointPositions rest = k.canonical_joints(k.rest_pose());

  // 1. Global similarity from the palm joints.
  std::vector<int> palm, trusted_palm;
  for (int c = 0; c < datasets::canonical::kCount; ++c)
    if (is_palm_joint(c) && targets.valid[c]) {
      palm.push_back(c);
      if (settings_.joint_weight[c] >= 0.5) trusted_palm.push_back(c);
    }
  if (trusted_palm.size() >= 3) palm = trusted_palm;
  if (palm.size() < 3)
    throw core::Error(fmt::format("hand IK: {} valid palm joints (wrist, thumb CMC, finger MCPs); at least 3 are needed", palm.size()));
  Eigen::Matrix3Xd src(3, palm.size()), dst(3, palm.size());
  for (std::size_t i = 0; i < palm.size(); ++i) {
    src.col(i) = rest.xyz_mm.col(palm[i]);
    dst.col(i) = targets.xyz_mm.col(palm[i]);
  }
  const Eigen::Matrix4d sim = Eigen::umeyama(src, dst, settings_.fit_global_scale);
  const Eigen::Matrix3d sr = sim.topLeftCorner<3, 3>();
  const double s = std::clamp(settings_.fit_global_scale ? std::cbrt(sr.determinant()) : 1.0, settings_.scale_min,
                              settings_.scale_max);
  const Eigen::Matrix3d r = sr / (settings_.fit_global_scale ? std::cbrt(sr.determinant()) : 1.0);
  pose.global_scale = s;
  set_rotation(pose, r);
  // y = s R x + t and FK puts x at p + s R (x - w_bind), so p = t + s R w_bind.
  pose.wrist_position_mm = sim.topRightCorner<3, 1>() + s * r * k.rig().bind_position_mm(rig::kWrist);

  // 2. Digit bone scales.
  if (settings_.fit_bone_scales) {
    for (int d = 0; d < datasets::canonical::kFingerCount; ++d)
      for (int l = 1; l < 4; ++l) {
        const int c = datasets::canonical::finger_joint(d, l), pc = datasets::canonical::finger_joint(d, l - 1);
        if (!targets.valid[c] || !targets.valid[pc]) continue;
        const double model = s * (rest.xyz_mm.col(c) - rest.xyz_mm.col(pc)).norm();
        const double ratio = (targets.xyz_mm.col(c) - targets.xyz_mm.col(pc)).norm() / model;
        pose.bone_length_scale[rig_joint_of_canonical(c)] = std::clamp(ratio, settings_.scale_min, settings_.scale_max);
      }
  }

  // 3. Levenberg-Marquardt over translation, rotation and angles.
  std::vector<int> used;
  for (int c = 0; c < datasets::canonical::kCount; ++c)
    if (targets.valid[c] && settings_.joint_weight[c] > 0) used.push_back(c);
  const int m = 3 * static_cast<int>(used.size());
  RigTransforms world;
  auto residual = [&](const HandPose& p, Eigen::VectorXd& out) {
    k.forward(p, world);
    out.resize(m);
    for (std::size_t i = 0; i < used.size(); ++i)
      out.segment<3>(3 * i) = std::sqrt(settings_.joint_weight[used[i]]) *
                              (world[rig_joint_of_canonical(used[i])].translation() - targets.xyz_mm.col(used[i]));
  };
  Eigen::VectorXd res, trial_res, probe;
  residual(pose, res);
  double cost = res.squaredNorm(), lambda = settings_.initial_damping;
  Eigen::MatrixXd jac(m, kParams);
  int it = 0;
  for (; it < settings_.max_iterations; ++it) {
    for (int j = 0; j < kParams; ++j) {
      // Angles at an upper limit are probed downwards, so that the difference stays inside the limits.
      double h = j < 3 ? 1e-4 : 1e-6;
      if (j >= kGlobalDofs && pose.angles_rad[j - kGlobalDofs] + h > limits_.range(j - kGlobalDofs).max_deg * kRadPerDeg) h = -h;
      Eigen::Matrix<double, kParams, 1> e = Eigen::Matrix<double, kParams, 1>::Zero();
      e[j] = h;
      HandPose q = pose;
      q.wrist_position_mm += e.head<3>();
      if (j >= 3 && j < 6) set_rotation(q, Eigen::AngleAxisd(std::abs(h), Eigen::Vector3d::Unit(j - 3)).toRotationMatrix() * rotation_of(pose));
      if (j >= kGlobalDofs) q.angles_rad[j - kGlobalDofs] += h;
      residual(q, probe);
      jac.col(j) = (probe - res) / h;
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * res;
    bool accepted = false;
    double max_step = 0;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * (jtj.diagonal().array() + 1e-9).matrix();
      const Eigen::Matrix<double, kParams, 1> delta = a.ldlt().solve(-g);
      max_step = delta.cwiseAbs().maxCoeff();
      const HandPose trial = step(pose, delta, limits_);
      residual(trial, trial_res);
      const double trial_cost = trial_res.squaredNorm();
      if (trial_cost < cost) {
        pose = trial;
        res = trial_res;
        cost = trial_cost;
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
      } else {
        lambda *= 4.0;
      }
    }
    if (!accepted || max_step < settings_.step_tolerance) {
      ++it;
      break;
    }
  }

  HandIkResult out = evaluate(pose, targets);
  out.iterations = it;
  return out;
}

HandIkResult HandIk::evaluate(const HandPose& pose, const datasets::JointPositions& targets) const {
  HandIkResult out;
  out.pose = pose;
  out.residual_mm.assign(datasets::canonical::kCount, -1.0);
  const datasets::JointPositions fitted = kinematics_->canonical_joints(pose);
  double sum = 0;
  for (int c = 0; c < datasets::canonical::kCount; ++c) {
    if (!targets.valid[c]) continue;
    const double e = (fitted.xyz_mm.col(c) - targets.xyz_mm.col(c)).norm();
    out.residual_mm[c] = e;
    sum += e;
    out.max_residual_mm = std::max(out.max_residual_mm, e);
    ++out.valid_joints;
  }
  out.mean_residual_mm = out.valid_joints ? sum / out.valid_joints : 0.0;
  return out;
}

}  // namespace hf::hand
