#include "models/rer/frame_feature_reader.hpp"

#include "datasets/core/parallel_failures.hpp"
#include "models/rer/depth_features.hpp"
#include "models/rer/perturbed_samples.hpp"

#include <map>

namespace hf::rer {

Eigen::MatrixXf FrameFeatureReader::operator()(const Eigen::MatrixXd& states, const std::vector<std::size_t>& samples) const {
  // Rows of each frame, in the order asked.
  std::map<std::size_t, std::vector<std::size_t>> rows_of_frame;
  for (std::size_t r = 0; r < samples.size(); ++r) rows_of_frame[sample_frame_.at(samples[r])].push_back(r);
  const std::vector<std::pair<std::size_t, std::vector<std::size_t>>> groups(rows_of_frame.begin(), rows_of_frame.end());
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(static_cast<Eigen::Index>(samples.size()), offsets_mm_.cols());
  core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t g = 0; g < groups.size(); ++g)
    failures.run(g, [&] {
      const datasets::Frame f = data_.load(groups[g].first);
      for (const std::size_t r : groups[g].second) {
        const Eigen::Matrix3Xd joints = state_to_joints(states.col(static_cast<Eigen::Index>(samples[r])));
        read_features(f, joints, offsets_mm_, depth_range_mm_, out.row(static_cast<Eigen::Index>(r)).data());
      }
    });
  failures.rethrow();
  return out;
}

}  // namespace hf::rer
