#pragma once
// Stage 3c: false-positive rejection by an RBF epsilon-support-vector regressor (cv::ml::SVM,
// EPS_SVR) on the ray feature: trained with target 1 for hand blobs and 0 for non-hand blobs, its
// output is the blob's confidence.
//
// Model file (HDF5, written atomically): the shared header of models/model_file.hpp with kind
// "fingertip-blob-svr", format_version 1 (provenance, training_data = blob counts); root
// attributes ray_count, ray_step_deg, hand_samples, non_hand_samples; dataset "opencv_svm" holds
// the OpenCV model text (uint8) as written by cv::FileStorage.
#include "datasets/core/provenance.hpp"

#include <filesystem>
#include <memory>
#include <opencv2/ml.hpp>
#include <vector>

namespace hf::fingertip {

inline constexpr const char* kBlobClassifierKind = "fingertip-blob-svr";

struct SvrParameters {
  double c = 4.0;          // soft-margin cost
  double gamma = 0.5;      // RBF width (features in decimetres)
  double epsilon = 0.1;    // insensitive tube of the regression
  int max_iterations = 20000;
  nlohmann::json to_json() const { return {{"c", c}, {"gamma", gamma}, {"epsilon", epsilon}, {"max_iterations", max_iterations}}; }
};

struct LabelledFeature {
  std::vector<float> feature;
  bool is_hand = false;
};

class BlobClassifier {
 public:
  BlobClassifier() = default;
  // Throws hf::core::Error when the samples are empty, of unequal length, or of one class only.
  static BlobClassifier train(const std::vector<LabelledFeature>& samples, const SvrParameters& params,
                              int ray_count, double ray_step_deg, core::Provenance provenance);
  static BlobClassifier load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;

  bool empty() const { return !svm_; }
  double confidence(const std::vector<float>& feature) const;
  int ray_count() const { return ray_count_; }
  double ray_step_deg() const { return ray_step_deg_; }
  const core::Provenance& provenance() const { return provenance_; }
  int hand_samples() const { return hand_samples_; }
  int non_hand_samples() const { return non_hand_samples_; }

 private:
  cv::Ptr<cv::ml::SVM> svm_;
  int ray_count_ = 0;
  double ray_step_deg_ = 0;
  int hand_samples_ = 0, non_hand_samples_ = 0;
  core::Provenance provenance_;
};

}  // namespace hf::fingertip
