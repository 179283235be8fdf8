#include "train/retrieval_database_build.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/dataset_pack.hpp"
#include "labeling/pose_params.hpp"
#include "models/hand/hand_pose.hpp"
#include "models/retrieval/farthest_point_sampling.hpp"
#include "models/retrieval/retrieval_file.hpp"

#include <chrono>
#include <fmt/format.h>
#include <omp.h>

namespace hf::train {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Step 3 for one pack: every frame with a hand (the database's segmentation, no ground truth), all
// its joints labelled and an IK-fitted /pose, appended to the large and the small database; returns
// the pack's frame count.
std::size_t add_real_frames(retrieval::RetrievalDatabase& db, const std::filesystem::path& path, RetrievalBuildSummary* sum) {
  const datasets::DatasetPack pack(path);
  const std::string where = path.string();
  if (pack.header().pose_param_names != labeling::pose_param_names())
    throw core::Error(fmt::format("{}: the real frames need the IK-fitted /pose of hf-label relabel ({})", where,
                                  pack.header().pose_param_names.empty() ? "the pack has none" : "its names differ"));
  if (pack.camera().y_up != db.camera.y_up)
    throw core::Error(fmt::format("{}: its camera's xyz is {} but the render camera's ({}) is {}", where, pack.camera().y_up ? "y-up" : "y-down",
                                  db.camera.name, db.camera.y_up ? "y-up" : "y-down"));
  const int J = db.joint_count;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const datasets::Frame frame = pack.load(i);
    ++sum->real_frames;
    const datasets::JointPositions truth = datasets::canonical_joints(frame);
    bool labelled = truth.size() == J;
    for (int j = 0; j < truth.size() && labelled; ++j) labelled = truth.valid[static_cast<std::size_t>(j)] && truth.xyz_mm.col(j).allFinite();
    if (!labelled) continue;
    const std::vector<std::uint8_t> mask = segmentation::hand_region(frame, db.segmentation);
    const std::optional<retrieval::NormalisedQuery> q = retrieval::normalise_hand(frame, mask, db.tiny);
    if (!q) continue;
    const std::vector<double> params = pack.pose(i);
    const Eigen::Matrix<double, hand::kPoseDofs, 1> p = labeling::pose_from_params(params).to_vector();
    if (!p.allFinite()) throw core::Error(fmt::format("{}: frame {} has a non-finite IK-fitted pose", where, i));
    for (int k = 0; k < hand::kPoseDofs; ++k) db.poses.push_back(static_cast<float>(p(k)));
    for (int j = 0; j < J; ++j)
      for (int a = 0; a < 3; ++a) db.joints_mm.push_back(static_cast<float>(truth.xyz_mm(a, j) - q->centre_mm(a)));
    const std::size_t at = db.edges.size();
    db.edges.resize(at + retrieval::kPackedEdgeBytes);
    retrieval::pack_edges(q->edges, db.edges.data() + at);
    db.small_entries.push_back(static_cast<std::uint32_t>(db.size() - 1));
    db.small_tiny.insert(db.small_tiny.end(), q->tiny.begin(), q->tiny.end());
    ++sum->real_kept;
  }
  return pack.size();
}

// Evenly spaced row indices: min(count, n) of [0, n).
std::vector<std::size_t> spread(std::size_t n, std::size_t count) {
  count = std::min(count, n);
  std::vector<std::size_t> v(count);
  for (std::size_t k = 0; k < count; ++k) v[k] = k * n / count;
  return v;
}
}  // namespace

nlohmann::json RetrievalBuildSettings::to_json() const {
  nlohmann::json j = {{"synth", synth.to_json()},
          {"entries", entries},
          {"small_entries", small_entries},
          {"image_dimension", image_dimension},
          {"pose_dimension", pose_dimension},
          {"pca_rows", pca_rows},
          {"tiny_image", retrieval::tiny_settings_json(tiny)},
          {"segmentation", retrieval::segmentation_json(segmentation)}};
  if (!real_packs.empty()) {
    std::vector<std::string> names;
    for (const auto& p : real_packs) names.push_back(p.string());
    j["real_packs"] = names;
  }
  return j;
}

void RetrievalBuildSettings::validate() const {
  auto need = [](bool ok, const char* name, const char* range) {
    if (!ok) throw core::Error(fmt::format("retrieval database: '{}' must be {}", name, range));
  };
  need(entries >= 2 && entries <= 10'000'000, "entries", "in [2, 10000000]");
  need(small_entries >= 2 && small_entries <= entries, "small_entries", "in [2, entries]");
  need(image_dimension >= 1 && image_dimension <= 256, "image_dimension", "in [1, 256]");
  need(pose_dimension >= 1 && pose_dimension <= 63, "pose_dimension", "in [1, 63]");
  need(pca_rows >= 2 && pca_rows <= 20000, "pca_rows", "in [2, 20000]");
  need(tiny.box_mm >= 50 && tiny.box_mm <= 1000, "box_mm", "in [50, 1000]");
  need(tiny.edge_step_mm > 0 && tiny.edge_step_mm <= 500, "edge_step_mm", "in (0, 500]");
  need(tiny.min_hand_px >= 1 && tiny.min_hand_px <= 100000, "min_hand_px", "in [1, 100000]");
  need(segmentation.strategy != segmentation::HandRegionStrategy::kJointRadius, "segmentation",
       "all-valid, nearest-component or bottom-edge (joint-radius reads the ground truth)");
  segmentation.check("retrieval database");
  synth.validate();
}

nlohmann::json RetrievalBuildSummary::to_json() const {
  return {{"rendered", rendered},           {"kept", kept},
          {"small", small},                 {"render_seconds", render_seconds},
          {"select_seconds", select_seconds}, {"pca_seconds", pca_seconds},
          {"real_frames", real_frames},     {"real_kept", real_kept}, {"real_seconds", real_seconds}};
}

retrieval::RetrievalDatabase build_retrieval_database(const RetrievalBuildSettings& settings_in, const std::string& tool,
                                                      RetrievalBuildSummary* summary) {
  RetrievalBuildSettings settings = settings_in;
  settings.synth.frames = settings.entries;
  settings.synth.noise.model = "none";
  settings.synth.scene = labeling::SceneSettings{};
  settings.synth.sequence = labeling::SequenceSettings{};  // independent poses, even from a sequences config
  settings.validate();
  RetrievalBuildSummary sum;
  const int J = datasets::canonical_layout().size();
  const std::size_t N = settings.entries;

  // 1. Render and normalise every entry.
  auto t0 = std::chrono::steady_clock::now();
  const labeling::SyntheticFrameGenerator gen(settings.synth);
  std::vector<float> poses(N * hand::kPoseDofs), joints(N * 3 * J);
  std::vector<std::uint8_t> edges(N * retrieval::kPackedEdgeBytes), tiny(N * retrieval::kTinyPixels), kept(N, 0);
  std::vector<std::unique_ptr<labeling::HandRenderer>> renderers(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& r : renderers) r = gen.make_renderer();
  core::ParallelFailures failures;
  const segmentation::HandRegionSettings all_valid;  // a clean render holds nothing but the hand
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t i = 0; i < N; ++i)
    failures.run(i, [&] {
      const labeling::SyntheticFrame f = gen.generate(i, *renderers[static_cast<std::size_t>(omp_get_thread_num())]);
      const std::vector<std::uint8_t> mask = segmentation::hand_region(f.frame, all_valid);
      const std::optional<retrieval::NormalisedQuery> q = retrieval::normalise_hand(f.frame, mask, settings.tiny);
      if (!q) return;
      kept[i] = 1;
      const Eigen::Matrix<double, hand::kPoseDofs, 1> p = f.pose.to_vector();
      for (int k = 0; k < hand::kPoseDofs; ++k) poses[i * hand::kPoseDofs + k] = static_cast<float>(p(k));
      for (int j = 0; j < J; ++j)
        for (int a = 0; a < 3; ++a) joints[(i * J + j) * 3 + a] = static_cast<float>(f.frame.joints.xyz_mm(a, j) - q->centre_mm(a));
      retrieval::pack_edges(q->edges, edges.data() + i * retrieval::kPackedEdgeBytes);
      std::copy(q->tiny.begin(), q->tiny.end(), tiny.begin() + static_cast<std::ptrdiff_t>(i * retrieval::kTinyPixels));
    });
  failures.rethrow();
  // Keep the entries with a hand, in index order.
  std::size_t n = 0;
  for (std::size_t i = 0; i < N; ++i) {
    if (!kept[i]) continue;
    if (n != i) {
      std::copy_n(poses.begin() + i * hand::kPoseDofs, hand::kPoseDofs, poses.begin() + n * hand::kPoseDofs);
      std::copy_n(joints.begin() + i * 3 * J, 3 * J, joints.begin() + n * 3 * J);
      std::copy_n(edges.begin() + i * retrieval::kPackedEdgeBytes, retrieval::kPackedEdgeBytes, edges.begin() + n * retrieval::kPackedEdgeBytes);
      std::copy_n(tiny.begin() + i * retrieval::kTinyPixels, retrieval::kTinyPixels, tiny.begin() + n * retrieval::kTinyPixels);
    }
    ++n;
  }
  if (n < settings.small_entries)
    throw core::Error(fmt::format("retrieval database: only {} of {} rendered entries show a hand, fewer than the {} small entries", n, N,
                                  settings.small_entries));
  poses.resize(n * hand::kPoseDofs), joints.resize(n * 3 * J), edges.resize(n * retrieval::kPackedEdgeBytes);
  sum.rendered = N, sum.kept = n, sum.render_seconds = seconds_since(t0);

  retrieval::RetrievalDatabase db;
  db.camera = gen.camera();
  db.tiny = settings.tiny;
  db.segmentation = settings.segmentation;
  db.joint_count = J;
  db.poses = std::move(poses);
  db.joints_mm = std::move(joints);
  db.edges = std::move(edges);

  // 2. The small database: farthest-point sampling on the joint-angle RMS distance (rendered entries).
  t0 = std::chrono::steady_clock::now();
  const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, hand::kPoseDofs, Eigen::RowMajor>> pose_rows(db.poses.data(),
                                                                                                         static_cast<Eigen::Index>(n), hand::kPoseDofs);
  db.small_entries = retrieval::farthest_point_sample(pose_rows, settings.small_entries);
  db.small_tiny.resize(db.small_entries.size() * retrieval::kTinyPixels);
  for (std::size_t s = 0; s < db.small_entries.size(); ++s)
    std::copy_n(tiny.begin() + db.small_entries[s] * retrieval::kTinyPixels, retrieval::kTinyPixels,
                db.small_tiny.begin() + static_cast<std::ptrdiff_t>(s * retrieval::kTinyPixels));
  tiny = {};
  sum.small = db.small_entries.size(), sum.select_seconds = seconds_since(t0);

  // 3. The real frames: appended to the large database and to the small one.
  t0 = std::chrono::steady_clock::now();
  nlohmann::json real_sources = nlohmann::json::array();
  for (const std::filesystem::path& path : settings.real_packs) {
    const std::size_t before = sum.real_kept;
    const std::size_t frames = add_real_frames(db, path, &sum);
    real_sources.push_back({{"pack", path.string()}, {"frames", frames}, {"kept", sum.real_kept - before}});
  }
  sum.real_seconds = seconds_since(t0);
  const std::size_t total = db.size();

  // 4. The two PCAs.
  t0 = std::chrono::steady_clock::now();
  const std::vector<std::size_t> image_rows = spread(db.small_entries.size(), settings.pca_rows);
  Eigen::MatrixXf images(static_cast<Eigen::Index>(image_rows.size()), retrieval::kTinyPixels);
  for (std::size_t r = 0; r < image_rows.size(); ++r)
    images.row(static_cast<Eigen::Index>(r)) = retrieval::tiny_vector(db.tiny_of_small(image_rows[r])).transpose();
  db.image_pca = retrieval::fit_pca(images, settings.image_dimension);
  const std::vector<std::size_t> pose_rows_used = spread(total, settings.pca_rows);
  Eigen::MatrixXf pose_table(static_cast<Eigen::Index>(pose_rows_used.size()), 3 * J);
  for (std::size_t r = 0; r < pose_rows_used.size(); ++r) pose_table.row(static_cast<Eigen::Index>(r)) = db.joints_of(pose_rows_used[r]).transpose();
  db.pose_pca = retrieval::fit_pca(pose_table, settings.pose_dimension);
  sum.pca_seconds = seconds_since(t0);

  db.provenance.tool = tool;
  db.provenance.seed = settings.synth.seed;
  db.provenance.config = settings.to_json();
  db.training_data = {{"source", settings.real_packs.empty() ? "rendered" : "rendered and real"},
                      {"rendered", N},
                      {"entries", total},
                      {"small_entries", db.small_entries.size()}};
  if (!settings.real_packs.empty())
    db.training_data["real"] = {{"packs", real_sources}, {"first_entry", n}, {"entries", total - n}, {"first_small_entry", sum.small}};
  db.check("retrieval database");
  if (summary) *summary = sum;
  return db;
}

}  // namespace hf::train
