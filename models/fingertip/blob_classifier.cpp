#include "models/fingertip/blob_classifier.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <opencv2/core/persistence.hpp>

namespace hf::fingertip {

namespace {
constexpr int kFormatVersion = 1;
// Rays of the contour feature: one per degree is far finer than any blob outline resolves.
constexpr std::int64_t kMaxRayCount = 360;
}  // namespace

BlobClassifier BlobClassifier::train(const std::vector<LabelledFeature>& samples, const SvrParameters& params,
                                     int ray_count, double ray_step_deg, core::Provenance provenance) {
  if (samples.empty()) throw core::Error("fingertip SVR training: no samples");
  const std::size_t dim = samples.front().feature.size();
  cv::Mat x(static_cast<int>(samples.size()), static_cast<int>(dim), CV_32F), y(static_cast<int>(samples.size()), 1, CV_32F);
  BlobClassifier c;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].feature.size() != dim)
      throw core::Error(fmt::format("fingertip SVR training: sample {} has {} values, the first has {}", i,
                              samples[i].feature.size(), dim));
    std::copy(samples[i].feature.begin(), samples[i].feature.end(), x.ptr<float>(static_cast<int>(i)));
    y.at<float>(static_cast<int>(i)) = samples[i].is_hand ? 1.0f : 0.0f;
    (samples[i].is_hand ? c.hand_samples_ : c.non_hand_samples_)++;
  }
  if (c.hand_samples_ == 0 || c.non_hand_samples_ == 0)
    throw core::Error(fmt::format("fingertip SVR training: needs both classes (hand {}, non-hand {})", c.hand_samples_,
                            c.non_hand_samples_));
  if (static_cast<int>(dim) != ray_count)
    throw core::Error(fmt::format("fingertip SVR training: features have {} values but ray_count is {}", dim, ray_count));
  c.svm_ = cv::ml::SVM::create();
  c.svm_->setType(cv::ml::SVM::EPS_SVR);
  c.svm_->setKernel(cv::ml::SVM::RBF);
  c.svm_->setC(params.c);
  c.svm_->setGamma(params.gamma);
  c.svm_->setP(params.epsilon);
  c.svm_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, params.max_iterations, 1e-6));
  c.svm_->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));
  c.ray_count_ = ray_count;
  c.ray_step_deg_ = ray_step_deg;
  provenance.config["svr"] = params.to_json();
  c.provenance_ = std::move(provenance);
  return c;
}

double BlobClassifier::confidence(const std::vector<float>& feature) const {
  if (!svm_) throw core::Error("fingertip SVR: no model loaded");
  if (static_cast<int>(feature.size()) != ray_count_)
    throw core::Error(fmt::format("fingertip SVR: feature has {} values, the model expects {}", feature.size(), ray_count_));
  cv::Mat x(1, ray_count_, CV_32F, const_cast<float*>(feature.data()));
  return std::clamp(static_cast<double>(svm_->predict(x)), 0.0, 1.0);
}

void BlobClassifier::save(const std::filesystem::path& path) const {
  if (!svm_) throw core::Error(fmt::format("{}: no trained fingertip SVR to save", path.string()));
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << svm_->getDefaultName() << "{";
  svm_->write(fs);
  fs << "}";
  const std::string text = fs.releaseAndGetString();
  core::h5::AtomicFile out(path);
  try {
  H5::Group root = out.file().openGroup("/");
  models::write_model_header(root, models::ModelFileHeader{kBlobClassifierKind, kFormatVersion, provenance_,
                                           {{"hand_blobs", hand_samples_}, {"non_hand_blobs", non_hand_samples_},
                                            {"sources", provenance_.config.value("training_sources", nlohmann::json::array())}}});
  core::h5::write_attribute(root, "ray_count", static_cast<std::int64_t>(ray_count_));
  core::h5::write_attribute(root, "ray_step_deg", ray_step_deg_);
  core::h5::write_attribute(root, "hand_samples", static_cast<std::int64_t>(hand_samples_));
  core::h5::write_attribute(root, "non_hand_samples", static_cast<std::int64_t>(non_hand_samples_));
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  core::h5::write_dataset(root, "opencv_svm", {bytes.size()}, bytes.data());
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write the model ({})", path.string(), core::h5::failure_cause(e)));
  }
  out.commit();
}

BlobClassifier BlobClassifier::load(const std::filesystem::path& path) {
  H5::H5File f = core::h5::open_read(path);
  H5::Group root = f.openGroup("/");
  const std::string where = path.string();
  const models::ModelFileHeader header = models::read_model_header(root, path, kBlobClassifierKind, {kFormatVersion});
  BlobClassifier c;
  // The ray feature's geometry: at least one ray, a step that turns by a finite angle within a circle.
  const std::int64_t rays = core::h5::read_int_attribute(root, "ray_count", where);
  if (rays < 1 || rays > kMaxRayCount)
    throw core::Error(fmt::format("{}: attribute ray_count is {}, outside [1, {}]", where, rays, kMaxRayCount));
  c.ray_count_ = static_cast<int>(rays);
  c.ray_step_deg_ = core::h5::read_double_attribute(root, "ray_step_deg", where);
  if (!(c.ray_step_deg_ > 0 && c.ray_step_deg_ <= 360))
    throw core::Error(fmt::format("{}: attribute ray_step_deg is {}, outside (0, 360]", where, c.ray_step_deg_));
  const auto count = [&](const char* name) {
    const std::int64_t v = core::h5::read_int_attribute(root, name, where);
    if (v < 0 || v > std::numeric_limits<int>::max())
      throw core::Error(fmt::format("{}: attribute {} is {}, outside [0, {}]", where, name, v, std::numeric_limits<int>::max()));
    return static_cast<int>(v);
  };
  c.hand_samples_ = count("hand_samples");
  c.non_hand_samples_ = count("non_hand_samples");
  c.provenance_ = header.provenance;
  const auto bytes = core::h5::read_dataset<std::uint8_t>(root, "opencv_svm", nullptr, where);
  try {
    c.svm_ = cv::Algorithm::loadFromString<cv::ml::SVM>(std::string(bytes.begin(), bytes.end()));
  } catch (const cv::Exception& e) {
    throw core::Error(fmt::format("{}: dataset opencv_svm is not a readable OpenCV SVM ({})", where, e.what()));
  }
  if (!c.svm_ || c.svm_->empty() || c.svm_->getVarCount() != c.ray_count_)
    throw core::Error(fmt::format("{}: dataset opencv_svm does not hold a trained SVM of {} inputs", where, c.ray_count_));
  // A NaN or infinite support vector, weight or offset makes every confidence NaN: refuse the model.
  cv::Mat alpha, index;
  const double rho = c.svm_->getDecisionFunction(0, alpha, index);
  if (!cv::checkRange(c.svm_->getSupportVectors()) || !cv::checkRange(alpha) || !std::isfinite(rho))
    throw core::Error(fmt::format("{}: dataset opencv_svm holds a support vector, weight or offset that is not finite", where));
  return c;
}

}  // namespace hf::fingertip
