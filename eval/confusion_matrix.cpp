#include "eval/confusion_matrix.hpp"

#include "datasets/hand_parts.hpp"

#include <cmath>
#include <limits>

namespace hf::eval {

void ConfusionMatrix::add(int truth, int predicted) {
  if (truth < 0 || truth >= n_) return;
  if (predicted < 0 || predicted >= n_) {
    if (outside_.empty()) outside_.assign(n_, 0);
    ++outside_[truth];
    return;
  }
  ++counts_[static_cast<std::size_t>(truth) * n_ + predicted];
}

void ConfusionMatrix::merge(const ConfusionMatrix& o) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += o.counts_[i];
  if (!o.outside_.empty()) {
    if (outside_.empty()) outside_.assign(n_, 0);
    for (int i = 0; i < n_; ++i) outside_[i] += o.outside_[i];
  }
}

std::uint64_t ConfusionMatrix::truth_total(int truth) const {
  std::uint64_t t = outside_.empty() ? 0 : outside_[truth];
  for (int p = 0; p < n_; ++p) t += count(truth, p);
  return t;
}

std::uint64_t ConfusionMatrix::total() const {
  std::uint64_t t = 0;
  for (int c = 0; c < n_; ++c) t += truth_total(c);
  return t;
}

double ConfusionMatrix::class_accuracy(int truth) const {
  const std::uint64_t t = truth_total(truth);
  return t ? static_cast<double>(count(truth, truth)) / static_cast<double>(t) : std::numeric_limits<double>::quiet_NaN();
}

double ConfusionMatrix::mean_class_accuracy() const {
  double s = 0;
  int k = 0;
  for (int c = 0; c < n_; ++c)
    if (truth_total(c)) s += class_accuracy(c), ++k;
  return k ? s / k : std::numeric_limits<double>::quiet_NaN();
}

double ConfusionMatrix::pixel_accuracy() const {
  std::uint64_t correct = 0;
  for (int c = 0; c < n_; ++c) correct += count(c, c);
  const std::uint64_t t = total();
  return t ? static_cast<double>(correct) / static_cast<double>(t) : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json ConfusionMatrix::to_json() const {
  nlohmann::json j;
  nlohmann::json names = nlohmann::json::array(), rows = nlohmann::json::array();
  for (int c = 0; c < n_; ++c) {
    const std::string name(datasets::part_name(static_cast<std::uint8_t>(c)));
    names.push_back(name);
    const double a = class_accuracy(c);
    j["per_class_accuracy"][name] = std::isnan(a) ? nlohmann::json(nullptr) : nlohmann::json(a);
    j["per_class_pixels"][name] = truth_total(c);
    nlohmann::json row = nlohmann::json::array();
    for (int p = 0; p < n_; ++p) row.push_back(count(c, p));
    rows.push_back(row);
  }
  j["classes"] = names;
  j["confusion_counts_truth_rows_predicted_columns"] = rows;
  const double m = mean_class_accuracy(), pa = pixel_accuracy();
  j["mean_class_accuracy"] = std::isnan(m) ? nlohmann::json(nullptr) : nlohmann::json(m);
  j["pixel_accuracy"] = std::isnan(pa) ? nlohmann::json(nullptr) : nlohmann::json(pa);
  j["scored_pixels"] = total();
  return j;
}

}  // namespace hf::eval
