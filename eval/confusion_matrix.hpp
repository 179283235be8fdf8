#pragma once
// Per-pixel classification scores: the confusion matrix of true against predicted part labels,
// the per-class accuracy (the fraction of a class's pixels labelled correctly, i.e. its recall),
// their mean over the classes that occur, and the overall pixel accuracy.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::eval {

class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int class_count) : n_(class_count), counts_(static_cast<std::size_t>(n_) * n_, 0) {}
  // Pixels whose truth is outside [0, class_count) are not scored; a prediction outside counts
  // as wrong.
  void add(int truth, int predicted);
  void merge(const ConfusionMatrix& o);
  int class_count() const { return n_; }
  std::uint64_t count(int truth, int predicted) const { return counts_[static_cast<std::size_t>(truth) * n_ + predicted]; }
  std::uint64_t truth_total(int truth) const;
  std::uint64_t total() const;
  double class_accuracy(int truth) const;  // NaN when the class never occurs
  double mean_class_accuracy() const;      // over classes that occur
  double pixel_accuracy() const;
  // {"classes": [...names], "per_class_accuracy": {...}, "mean_class_accuracy", "pixel_accuracy",
  //  "confusion_counts": [[truth rows]], "scored_pixels", "predicted_outside_classes"}
  nlohmann::json to_json() const;

 private:
  int n_;
  std::vector<std::uint64_t> counts_;
  std::vector<std::uint64_t> outside_;  // per truth: predictions outside the class range
};

}  // namespace hf::eval
