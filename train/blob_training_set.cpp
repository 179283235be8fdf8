#include "train/blob_training_set.hpp"

#include "labeling/fingertip_scenes/synthetic_hand.hpp"

#include "datasets/core/random_stream.hpp"

namespace hf::train {

namespace {
bool inside(const cv::Mat& mask, const Eigen::Vector3d& uvd) {
  const int u = static_cast<int>(std::lround(uvd.x())), v = static_cast<int>(std::lround(uvd.y()));
  return u >= 0 && v >= 0 && u < mask.cols && v < mask.rows && mask.at<std::uint8_t>(v, u);
}
constexpr std::uint64_t kHeldObjectStreams = std::uint64_t{1} << 40;
}  // namespace

fingertip::EstimatorSettings mining_settings(fingertip::EstimatorSettings s) {
  s.blobs.max_cluster_area_m2 = 0;
  s.blobs.min_area_m2 /= 3;
  s.blobs.max_area_m2 *= 3;
  return s;
}

TrainingSetCounts add_annotated_blobs(const datasets::FrameSource& source, const fingertip::HandModelEstimator& miner,
                                      std::pair<double, double> hand_area_window_m2,
                                      std::vector<fingertip::LabelledFeature>& samples, const std::function<void()>& on_frame) {
  TrainingSetCounts counts;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const datasets::Frame frame = source.load(i);
    ++counts.frames;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int n = 0;
    for (int j = 0; j < frame.joints.size(); ++j)
      if (frame.joints.valid[j]) {
        mean += frame.joints.xyz_mm.col(j);
        ++n;
      }
    const auto blobs = miner.blob_features(frame.depth, frame.camera);
    if (blobs.empty()) ++counts.frames_without_blob;
    for (const auto& b : blobs) {
      const bool hand = n > 0 && inside(b.blob.mask, frame.camera.xyz_to_uvd(Eigen::Vector3d(mean / n)));
      if (hand && (b.blob.area_m2 < hand_area_window_m2.first || b.blob.area_m2 > hand_area_window_m2.second)) continue;
      samples.push_back({b.feature, hand});
      ++(hand ? counts.hand_blobs : counts.non_hand_blobs);
    }
    if (on_frame) on_frame();
  }
  return counts;
}

TrainingSetCounts add_synthetic_blobs(const datasets::Camera& camera, std::size_t hands, std::size_t distractors, std::uint64_t seed,
                                      const fingertip::HandModelEstimator& estimator, std::vector<fingertip::LabelledFeature>& samples) {
  TrainingSetCounts counts;
  for (std::size_t i = 0; i < hands + distractors; ++i) {
    core::FrameRandomStream rng(seed, i);  // scene i's own stream: the set does not depend on the order of drawing
    const bool hand = i < hands;
    const datasets::DepthImage depth = hand ? labeling::make_synthetic_hand(camera, labeling::random_hand_pose(rng)).scene.render()
                                  : labeling::make_distractor_scene(camera, rng).render();
    ++counts.frames;
    const auto blobs = estimator.blob_features(depth, camera);
    if (blobs.empty()) ++counts.frames_without_blob;
    for (const auto& b : blobs) {
      samples.push_back({b.feature, hand});
      ++(hand ? counts.hand_blobs : counts.non_hand_blobs);
    }
  }
  return counts;
}

TrainingSetCounts add_held_object_blobs(const datasets::Camera& camera, std::size_t scenes, std::uint64_t seed,
                                        const fingertip::HandModelEstimator& estimator,
                                        std::vector<fingertip::LabelledFeature>& samples) {
  TrainingSetCounts counts;
  for (std::size_t i = 0; i < scenes; ++i) {
    core::FrameRandomStream rng(seed, kHeldObjectStreams + i);
    const labeling::HeldObjectScene s = labeling::make_held_object_scene(camera, rng, i % 2 == 1);
    ++counts.frames;
    const auto blobs = estimator.blob_features(s.scene.render(), camera);
    if (blobs.empty()) ++counts.frames_without_blob;
    for (const auto& b : blobs) {
      const bool hand = s.has_hand && inside(b.blob.mask, camera.xyz_to_uvd(s.hand_palm_center_mm));
      samples.push_back({b.feature, hand});
      ++(hand ? counts.hand_blobs : counts.non_hand_blobs);
    }
  }
  return counts;
}

std::size_t balance_classes(std::vector<fingertip::LabelledFeature>& samples) {
  std::vector<std::size_t> hands, others;
  for (std::size_t i = 0; i < samples.size(); ++i) (samples[i].is_hand ? hands : others).push_back(i);
  if (hands.empty() || others.empty()) return 0;
  const std::vector<std::size_t>& minority = hands.size() < others.size() ? hands : others;
  const std::size_t missing = std::max(hands.size(), others.size()) - minority.size();
  samples.reserve(samples.size() + missing);
  for (std::size_t k = 0; k < missing; ++k) samples.push_back(samples[minority[k % minority.size()]]);
  return missing;
}

}  // namespace hf::train
