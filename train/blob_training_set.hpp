#pragma once
// Training samples for the blob SVR (stage 3): the ray features of the clusters that stage 2 keeps,
// labelled hand when the frame's annotated hand lies on the cluster (the projection of the mean of
// the annotated joints falls inside its mask) and non-hand otherwise; plus synthetic hands
// (positives) and synthetic distractors - forearm only, boxes, ball on a stick, plane strips,
// cylinders - (negatives).
#include "datasets/frame.hpp"
#include "models/fingertip/blob_classifier.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace hf::train {

struct TrainingSetCounts {
  std::size_t frames = 0;
  std::size_t hand_blobs = 0, non_hand_blobs = 0;
  std::size_t frames_without_blob = 0;
};

// Appends the blobs of every frame of `source` to `samples`.
TrainingSetCounts add_annotated_blobs(const datasets::FrameSource& source, const fingertip::HandModelEstimator& estimator,
                                      std::vector<fingertip::LabelledFeature>& samples, const std::function<void()>& on_frame = {});
// Appends blobs of `hands` synthetic hands and `distractors` synthetic non-hand scenes, seeded.
TrainingSetCounts add_synthetic_blobs(const datasets::Camera& camera, std::size_t hands, std::size_t distractors, std::uint64_t seed,
                                      const fingertip::HandModelEstimator& estimator, std::vector<fingertip::LabelledFeature>& samples);

}  // namespace hf::train
