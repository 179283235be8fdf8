#include "eval/worst_frame_figures.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/ground_truth.hpp"
#include "eval/evaluation_csv.hpp"
#include "eval/frame_overlay.hpp"
#include "eval/worst_frames.hpp"

#include <fmt/format.h>
#include <map>

namespace hf::eval {

namespace fs = std::filesystem;
using nlohmann::json;

json write_worst_frame_figures(const EvalRun& run, const fs::path& dir, std::size_t count) {
  json out = json::object();
  if (count == 0) return out;
  if (run.predictions.size() != run.methods.size())
    throw core::Error(fmt::format("worst frames: {} methods but {} prediction sets", run.methods.size(), run.predictions.size()));
  const datasets::GroundTruthSpec spec{run.config.dataset, run.config.gt, run.config.split};
  const datasets::JointLayout& layout = datasets::benchmark_joints(run.gt.poses.joint_set).layout;
  std::map<std::size_t, std::optional<datasets::DepthImage>> depth_cache;
  std::string depth_note;
  auto depth_of = [&](std::size_t frame) -> const datasets::DepthImage* {
    auto it = depth_cache.find(frame);
    if (it == depth_cache.end()) {
      std::optional<datasets::DepthImage> d;
      try {
        d = datasets::ground_truth_depth(spec, run.gt, frame);
        if (!d && depth_note.empty()) depth_note = "the ground truth is a label file: skeletons only";
      } catch (const core::Error& e) {
        depth_note = fmt::format("depth not readable ({}): skeletons only", e.what());
      }
      it = depth_cache.emplace(frame, std::move(d)).first;
    }
    return it->second ? &*it->second : nullptr;
  };
  const fs::path folder = dir / "worst_frames";
  for (std::size_t k = 0; k < run.methods.size(); ++k) {
    const MethodEvaluation& m = run.methods[k];
    const WorstFrames worst = worst_frames(m, count);
    json frames = json::array();
    for (std::size_t r = 0; r < worst.frames.size(); ++r) {
      if (r == 0) {
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec) throw core::Error(fmt::format("{}: cannot create the folder ({})", folder.string(), ec.message()));
      }
      const WorstFrame& w = worst.frames[r];
      const std::string joint = w.worst_joint >= 0 ? layout.joint_name(w.worst_joint) : "";
      FrameOverlay o;
      o.camera = &run.gt.camera;
      o.layout = &layout;
      o.ground_truth = &run.gt.poses;
      o.gt_frame = w.frame;
      o.prediction = &run.predictions[k];
      o.pred_frame = w.evaluated_index;
      o.depth = depth_of(w.frame);
      o.worst_joint = w.worst_joint;
      o.caption = fmt::format("#{} frame {}: max {:.1f} mm at {}", r + 1, w.frame, w.max_error_mm, joint);
      const std::string name = fmt::format("{}_{}.png", file_name_part(m.name), r + 1);
      core::write_file_atomically(folder / name, encode_frame_overlay_png(o));
      frames.push_back({{"rank", r + 1},
                        {"frame", w.frame},
                        {"frame_id", m.frame_ids[w.evaluated_index]},
                        {"sequence", m.sequences[w.evaluated_index]},
                        {"max_error_mm", w.max_error_mm},
                        {"mean_error_mm", w.mean_error_mm},
                        {"worst_joint", joint},
                        {"image", (fs::path("worst_frames") / name).generic_string()}});
    }
    out[m.name] = {{"frames", frames},
                   {"frames_with_failed_joints", worst.frames_with_failed_joints},
                   {"depth", depth_note.empty() ? "from the ground truth's frames" : depth_note}};
  }
  return out;
}

}  // namespace hf::eval
