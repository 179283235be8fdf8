#pragma once
// Training samples for the blob SVR (stage 3): the ray features of the bottom-edge clusters of
// stage 2, labelled hand when the frame's annotated hand lies on the cluster (the projection of the
// mean of the annotated joints falls inside its mask) and non-hand otherwise; plus synthetic hands
// (positives), synthetic distractors - forearm only, boxes, ball on a stick, plane strips,
// cylinders - and held-object scenes (cylinders, boxes, a second hand, a bare forearm, each on the
// bottom edge, with or without the user's hand beside it) as negatives.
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

// The settings blobs are mined with: every bottom-edge cluster becomes a sample, not only those the
// estimator would keep - each cluster gets the extra far ends (a forearm cut without its hand is a
// real negative), and the area window is widened to [min_area_m2 / 3, 3 max_area_m2].
fingertip::EstimatorSettings mining_settings(fingertip::EstimatorSettings settings);

// Appends the blobs of every frame of `source` to `samples`, mined with `miner`
// (mining_settings) and labelled by the annotation. Hand blobs are kept only when their area lies
// in `hand_area_window_m2` (what the estimator's stage 2 passes on); non-hand blobs all.
TrainingSetCounts add_annotated_blobs(const datasets::FrameSource& source, const fingertip::HandModelEstimator& miner,
                                      std::pair<double, double> hand_area_window_m2,
                                      std::vector<fingertip::LabelledFeature>& samples, const std::function<void()>& on_frame = {});
// Appends blobs of `hands` synthetic hands and `distractors` synthetic non-hand scenes, seeded.
TrainingSetCounts add_synthetic_blobs(const datasets::Camera& camera, std::size_t hands, std::size_t distractors, std::uint64_t seed,
                                      const fingertip::HandModelEstimator& estimator, std::vector<fingertip::LabelledFeature>& samples);
// Appends the blobs of `scenes` held-object scenes (labeling::make_held_object_scene; every second
// one with the user's hand beside the object): a blob is a hand when the hand's palm centre projects
// inside it. Streams (seed, 2^40 + i): apart from add_synthetic_blobs'.
TrainingSetCounts add_held_object_blobs(const datasets::Camera& camera, std::size_t scenes, std::uint64_t seed,
                                        const fingertip::HandModelEstimator& estimator,
                                        std::vector<fingertip::LabelledFeature>& samples);

// Class balance: the smaller class is repeated, cycling through its samples in order, until both
// classes have as many samples as the larger (an SVR has no class weights; a repeated sample
// weighs as a doubled cost). Returns how many samples were added.
std::size_t balance_classes(std::vector<fingertip::LabelledFeature>& samples);

}  // namespace hf::train
