#include "datasets/dataset_check.hpp"

#include "datasets/core/parallel_failures.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace hf::datasets {

namespace {
struct FrameResult {
  std::string sequence, error;
  bool has_depth = false;
  std::size_t valid = 0, invalid = 0, bad_depth = 0, outside = 0;
  std::vector<float> gaps_mm;
};

FrameResult check_frame(const FrameSource& source, std::size_t index) {
  FrameResult r;
  Frame f;
  try {
    f = source.load(index);
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  r.sequence = f.sequence;
  r.has_depth = !f.depth.empty();
  for (int j = 0; j < f.joints.size(); ++j) {
    if (!f.joints.valid[j]) {
      ++r.invalid;
      continue;
    }
    ++r.valid;
    const Eigen::Vector3d p = f.joints.xyz_mm.col(j);
    if (!p.allFinite() || p.z() <= 0) {
      ++r.bad_depth;
      if (r.error.empty()) r.error = fmt::format("{}: joint {} has depth {} mm", f.id, f.layout ? f.layout->joint_name(j) : std::to_string(j), p.z());
      continue;
    }
    const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(p);
    if (!f.camera.contains(uvd.x(), uvd.y())) {
      ++r.outside;
      continue;
    }
    if (!r.has_depth) continue;
    const int u = static_cast<int>(uvd.x()), v = static_cast<int>(uvd.y());
    if (u < f.depth.width() && v < f.depth.height() && f.depth.valid(u, v))
      r.gaps_mm.push_back(static_cast<float>(std::abs(f.depth.depth_mm(u, v) - uvd.z())));
  }
  return r;
}
}  // namespace

DatasetCheckReport check_dataset(const FrameSource& source, core::Progress* progress) {
  const std::size_t n = source.size();
  std::vector<FrameResult> results(n);
  core::ParallelFailures failures;  // a frame's own failure is in its result; this is for anything else
#pragma omp parallel for schedule(dynamic, 16)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    failures.run(static_cast<std::size_t>(i), [&] { results[i] = check_frame(source, static_cast<std::size_t>(i)); });
    if (progress) progress->tick();
  }
  failures.rethrow();
  DatasetCheckReport report;
  report.dataset = source.name();
  report.frames = n;
  std::map<std::string, std::size_t> index_of;
  std::vector<std::vector<float>> gaps;
  for (FrameResult& r : results) {
    const std::string key = r.error.empty() || !r.sequence.empty() ? r.sequence : std::string("(undecoded)");
    auto [it, inserted] = index_of.emplace(key, report.sequences.size());
    if (inserted) {
      report.sequences.push_back(SequenceCheck{key});
      gaps.emplace_back();
    }
    SequenceCheck& s = report.sequences[it->second];
    ++s.frames;
    if (!r.error.empty()) {
      ++report.failure_count;
      if (report.failures.size() < 20) report.failures.push_back(r.error);
      if (r.sequence.empty()) {
        ++s.decode_failures;
        continue;
      }
    }
    report.frames_with_depth += r.has_depth ? 1 : 0;
    s.joints_valid += r.valid;
    s.joints_invalid += r.invalid;
    s.joints_bad_depth += r.bad_depth;
    s.joints_outside_image += r.outside;
    auto& g = gaps[it->second];
    g.insert(g.end(), r.gaps_mm.begin(), r.gaps_mm.end());
  }
  for (std::size_t k = 0; k < report.sequences.size(); ++k) {
    auto& g = gaps[k];
    report.sequences[k].depth_samples = g.size();
    if (g.empty()) continue;
    std::nth_element(g.begin(), g.begin() + g.size() / 2, g.end());
    report.sequences[k].median_depth_gap_mm = g[g.size() / 2];
  }
  return report;
}

}  // namespace hf::datasets
