#pragma once
// The small database (thesis Fig. 4.2): greedy farthest-point sampling of the large database's poses
// on the joint-angle RMS distance. Start from entry 0; then repeatedly add the entry farthest from
// every entry chosen so far,
//   i_{m+1} = argmax_i min_{j ≤ m} d(p_i, p_{i_j}),
//   d(p, p')² = ( Σ_{k=1..20} (θ_k − θ'_k)² + 3 ∠(R, R')² ) / 23,
// the 20 articulation angles and the geodesic angle between the global rotations counted as three
// angles (the thesis's database spans hand shapes × rotations; both make the image). Ties go to
// the lowest index, so the selection does not depend on the thread count.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hf::retrieval {

// `poses`: N × 26 (hand::HandPose::to_vector: translation, axis-angle, 20 angles). Returns the
// min(count, N) chosen rows in the order chosen.
std::vector<std::uint32_t> farthest_point_sample(const Eigen::MatrixXf& poses, std::size_t count);

// d(p, p') above, radians.
double joint_angle_rms_distance(const Eigen::Ref<const Eigen::VectorXf>& a, const Eigen::Ref<const Eigen::VectorXf>& b);

}  // namespace hf::retrieval
