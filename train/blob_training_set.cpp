#include "train/blob_training_set.hpp"

#include "labeling/fingertip_scenes/synthetic_hand.hpp"

#include "datasets/core/random_stream.hpp"

namespace hf::train {

namespace {
bool inside(const cv::Mat& mask, const Eigen::Vector3d& uvd) {
  const int u = static_cast<int>(std::lround(uvd.x())), v = static_cast<int>(std::lround(uvd.y()));
  return u >= 0 && v >= 0 && u < mask.cols && v < mask.rows && mask.at<std::uint8_t>(v, u);
}
}  // namespace

TrainingSetCounts add_annotated_blobs(const datasets::FrameSource& source, const fingertip::HandModelEstimator& estimator,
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
    const auto blobs = estimator.blob_features(frame.depth, frame.camera);
    if (blobs.empty()) ++counts.frames_without_blob;
    for (const auto& b : blobs) {
      const bool hand = n > 0 && inside(b.blob.mask, frame.camera.xyz_to_uvd(Eigen::Vector3d(mean / n)));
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

}  // namespace hf::train
