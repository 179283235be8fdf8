#include "eval/predict/bench/retrieval_bench.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/bench_clock.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/pack_list.hpp"
#include "models/retrieval/retrieval_file.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>
#include <string>

namespace hf::predict {

namespace {
using core::bench::thread_cpu_seconds;
using core::bench::load_average_1min;


struct Run {
  std::string name;
  retrieval::SearchStage stage;
  retrieval::DistanceTransformFunction transform;
};

struct RunFigures {
  double seconds = 0, wall_seconds = 0;
  std::size_t queries = 0;              // frames searched (a hand found)
  std::vector<double> frame_error_mm;   // per frame, -1 where no hand or no ground truth
};

// Mean joint error of one frame over the joints valid in both; -1 when none is.
double frame_error_mm(const retrieval::SearchResult& r, const datasets::JointPositions& truth) {
  if (!r.hand) return -1;
  double sum = 0;
  int n = 0;
  for (int j = 0; j < truth.size(); ++j)
    if (truth.valid[static_cast<std::size_t>(j)]) {
      const Eigen::Vector3d p = r.centre_mm + r.pose_mm.segment<3>(3 * j).cast<double>();
      sum += (p - truth.xyz_mm.col(j)).norm(), ++n;
    }
  return n ? sum / n : -1.0;
}

RunFigures run_stage(const retrieval::RetrievalDatabase& db, const retrieval::SearchIndex& index, retrieval::SearchSettings settings,
                     const Run& run, const std::vector<datasets::Frame>& frames, const std::vector<datasets::JointPositions>& truth) {
  settings.stage = run.stage;
  retrieval::RetrievalTracker tracker(db, index, settings, run.transform);
  RunFigures f;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i == 0 || frames[i].sequence != frames[i - 1].sequence) tracker.reset();
    const double t = thread_cpu_seconds();
    const auto w = std::chrono::steady_clock::now();
    const retrieval::SearchResult r = tracker.track(frames[i]);
    f.seconds += thread_cpu_seconds() - t;
    f.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - w).count();
    f.queries += r.hand ? 1 : 0;
    f.frame_error_mm.push_back(frame_error_mm(r, truth[i]));
  }
  return f;
}

double mean_of_valid(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (x >= 0) s += x, ++n;
  return n ? s / static_cast<double>(n) : 0.0;
}

// µs per transform of `edges`, over `repeats` passes.
double transform_microseconds(retrieval::DistanceTransformFunction transform, const std::vector<retrieval::EdgeImage>& edges, int repeats,
                              double* checksum) {
  const double t = thread_cpu_seconds();
  double sum = 0;
  for (int r = 0; r < repeats; ++r)
    for (const retrieval::EdgeImage& e : edges) sum += transform(e)[static_cast<std::size_t>(r) % retrieval::kTinyPixels];
  *checksum = sum;
  return 1e6 * (thread_cpu_seconds() - t) / static_cast<double>(edges.size() * static_cast<std::size_t>(repeats));
}

}  // namespace

nlohmann::json run_retrieval_bench_report(const std::filesystem::path& model, const std::vector<std::filesystem::path>& packs,
                                          std::size_t max_frames, const retrieval::SearchSettings& settings) {
  settings.check("bench-retrieval");
  const retrieval::RetrievalDatabase db = retrieval::load_retrieval_database(model);
  const retrieval::SearchIndex index = retrieval::build_search_index(db);
  const datasets::PackList data(packs);
  const std::size_t n = std::min(max_frames, data.size());
  if (n == 0) throw core::Error("bench-retrieval: no frames");
  std::vector<datasets::Frame> frames;
  std::vector<datasets::JointPositions> truth;
  for (std::size_t i = 0; i < n; ++i) frames.push_back(data.load(i)), truth.push_back(datasets::canonical_joints(frames.back()));
  const double load_start = load_average_1min();

  using retrieval::SearchStage;
  // The four stages, then the refinement with every sample's full transform (ours, then OpenCV's:
  // the search as it was before), each measured against the fast refinement.
  const std::vector<Run> runs = {{"kdtree", SearchStage::kKdTree, nullptr},
                                 {"chamfer", SearchStage::kChamfer, nullptr},
                                 {"blend", SearchStage::kBlend, nullptr},
                                 {"refine", SearchStage::kRefine, nullptr},
                                 {"refine_full_transforms", SearchStage::kRefine, &retrieval::distance_transform},
                                 {"refine_opencv_transforms", SearchStage::kRefine, &retrieval::distance_transform_opencv}};
  std::vector<RunFigures> figures;
  for (const Run& run : runs) figures.push_back(run_stage(db, index, settings, run, frames, truth));

  std::vector<retrieval::EdgeImage> edges;
  for (std::size_t i = 0; i < std::min<std::size_t>(db.size(), 2000); ++i) edges.push_back(db.edges_of(i * (db.size() / std::min<std::size_t>(db.size(), 2000))));
  double sum_ours = 0, sum_opencv = 0;
  const double us_ours = transform_microseconds(&retrieval::distance_transform, edges, 5, &sum_ours);
  const double us_opencv = transform_microseconds(&retrieval::distance_transform_opencv, edges, 5, &sum_opencv);

  nlohmann::json r;
  r["model"] = model.string();
  r["entries"] = db.size();
  r["small_entries"] = db.small_size();
  r["data"] = data.identity();
  r["frames"] = n;
  r["search"] = settings.to_json();
  fmt::print("hierarchical retrieval, {} entries ({} small), {} frames, single thread (CPU time of each query)\n", db.size(), db.small_size(), n);
  fmt::print("  {:<26} {:>10} {:>10} {:>10} {:>12} {:>14}\n", "stage", "error mm", "ms/query", "queries/s", "wall ms/query", "speed/before");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunFigures& f = figures[k];
    const double ms = f.queries ? 1000 * f.seconds / static_cast<double>(f.queries) : 0;
    const double qps = f.seconds > 0 ? static_cast<double>(f.queries) / f.seconds : 0;
    // The stage before: the previous stage; for the full-transform refinements, the fast refinement.
    const std::size_t before = k == 0 ? 0 : (k > 3 ? 3 : k - 1);
    const double ratio = k == 0 || figures[k].seconds <= 0 ? 1.0 : (figures[before].seconds / static_cast<double>(std::max<std::size_t>(1, figures[before].queries))) /
                                                                     (f.seconds / static_cast<double>(std::max<std::size_t>(1, f.queries)));
    const double err = mean_of_valid(f.frame_error_mm);
    const double wall_ms = f.queries ? 1000 * f.wall_seconds / static_cast<double>(f.queries) : 0;
    r["stages"].push_back({{"name", runs[k].name}, {"mean_error_mm", err}, {"queries", f.queries}, {"ms_per_query", ms}, {"wall_ms_per_query", wall_ms},
                           {"queries_per_second", qps}, {"speed_over", runs[before].name}, {"speed_ratio", ratio},
                           {"per_frame_error_mm", f.frame_error_mm}});
    fmt::print("  {:<26} {:>10.2f} {:>10.3f} {:>10.1f} {:>12.3f} {:>8.3f} × {}\n", runs[k].name, err, ms, qps, wall_ms, ratio,
               k == 0 ? "-" : runs[before].name);
  }
  r["transform_us"] = {{"envelope", us_ours}, {"opencv", us_opencv}, {"images", edges.size()}, {"checksum_equal", sum_ours == sum_opencv}};
  fmt::print("  distance transform of a 64 x 64 edge image: ours {:.2f} us, OpenCV {:.2f} us ({:.2f} x){}\n", us_ours, us_opencv,
             us_opencv / us_ours, sum_ours == sum_opencv ? "" : " (values differ!)");
  r["load_average_1min_at_start"] = load_start;
  r["load_average_1min_at_end"] = load_average_1min();
  r["goal_queries_per_second"] = 100;
  r["provenance"] = core::Provenance{"hf-predict bench-retrieval", core::tool_version(), core::git_revision(), 0, r["search"]}.to_json();
  fmt::print("  load average (1 min): {:.2f} at the start, {:.2f} at the end\n", load_start, r["load_average_1min_at_end"].get<double>());
  return r;
}

}  // namespace hf::predict
