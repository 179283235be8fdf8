#include "eval/worst_frames.hpp"

#include <algorithm>
#include <cmath>

namespace hf::eval {

WorstFrames worst_frames(const MethodEvaluation& m, std::size_t count) {
  WorstFrames out;
  std::vector<std::size_t> ranked;
  for (std::size_t f = 0; f < m.frame_max_error_mm.size(); ++f) {
    const double e = m.frame_max_error_mm[f];
    if (std::isinf(e)) ++out.frames_with_failed_joints;
    else if (std::isfinite(e)) ranked.push_back(f);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](std::size_t a, std::size_t b) { return m.frame_max_error_mm[a] > m.frame_max_error_mm[b]; });
  ranked.resize(std::min(ranked.size(), count));
  for (const std::size_t f : ranked) {
    WorstFrame w{f, m.frames.begin + f, m.frame_max_error_mm[f], m.frame_mean_error_mm[f], -1};
    double worst = -1;
    for (const int j : m.joint_indices) {
      const double e = m.errors.at(f, j);
      if (JointErrors::evaluated(e) && e > worst) worst = e, w.worst_joint = j;
    }
    out.frames.push_back(w);
  }
  return out;
}

}  // namespace hf::eval
