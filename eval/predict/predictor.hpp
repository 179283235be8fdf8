#pragma once
// The Predictor: one model family's prediction on one frame at a time, whatever the family. The
// driver (prediction_run.hpp) runs it over a dataset and writes what it predicts; the registry
// (predictor_registry.hpp) makes it from a model file's kind.
//
// Order of calls, per run: for a stateful predictor (a tracker), frames in dataset order on one
// thread, with begin_sequence() before the first frame of each sequence; for a stateless one,
// predict() from several threads at once (OpenMP, in any order), so it must not change shared
// state and its prediction of a frame must not depend on the others. Then finish(), once.
#include "datasets/core/provenance.hpp"
#include "datasets/frame.hpp"
#include "datasets/joint_layout.hpp"

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hf::predict {

// Per-pixel part labels of one frame, in [0, Predictor::part_class_count()).
struct FramePartLabels {
  // Full size: the label at each classified pixel, background off the hand, unlabelled at hand
  // pixels the family left out (datasets/hand_parts.hpp); the image a label pack stores.
  datasets::PartLabelImage image;
  std::vector<std::uint32_t> pixel;          // the classified pixels (y * width + x), the ones scored
  // Per classified pixel, its label before the family's filter of the labels; unset when no filter ran.
  std::optional<std::vector<std::uint8_t>> before_filter;
};

struct FramePrediction {
  datasets::JointPositions joints;       // in Predictor::joint_layout(), xyz mm in the frame's camera frame
  std::optional<FramePartLabels> parts;  // set by families with part_class_count() > 0
  std::map<std::string, std::uint64_t> figures;  // counts the driver sums over frames (name: JSON key)
  nlohmann::json record;                 // what finish() receives for this frame; null when it needs none
};

class Predictor {
 public:
  virtual ~Predictor() = default;

  // The `method` of the predictions file, e.g. "hand-part-rdf".
  virtual std::string method() const = 0;
  // The effective configuration (model file, settings after flags and the model's defaults), and
  // the seed of any random choice it makes (0 when it makes none): the run's provenance.
  virtual nlohmann::json config() const = 0;
  virtual std::uint64_t seed() const = 0;
  // The layout of FramePrediction::joints over a dataset of `data_layout`; the driver maps them
  // into the data's layout through the canonical skeleton when the two differ.
  virtual const datasets::JointLayout& joint_layout(const datasets::JointLayout& data_layout) const = 0;
  // The fingertip slots hold detections without finger identity (datasets/pose_set.hpp).
  virtual bool fingertips_unordered() const = 0;
  // The number of part classes of FramePrediction::parts; 0 when the family labels no pixels.
  virtual int part_class_count() const = 0;
  virtual bool stateful() const = 0;

  // Stateful predictors only: the frames that follow belong to a new sequence.
  virtual void begin_sequence(const std::string& /*sequence*/) {}
  // `frame_index`: the frame's index in the dataset, the key of any per-frame random stream.
  virtual FramePrediction predict(const datasets::Frame& frame, std::size_t frame_index) = 0;
  // After the last frame: every frame's `record` in dataset order and the provenance of the run's
  // outputs, for what a family writes beside the predictions (the AR estimator's --keypoints).
  virtual void finish(const std::vector<nlohmann::json>& /*records*/, const core::Provenance& /*provenance*/) {}
};

}  // namespace hf::predict
