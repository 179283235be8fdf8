#include "train/bench/rdf_bench.hpp"

#include "datasets/core/bench_clock.hpp"
#include "train/bench/xgboost_peer.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "eval/pixel_scoring.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"

#include <algorithm>
#include <limits>
#include <fmt/format.h>
#include <omp.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/ml.hpp>

namespace hf::train {

namespace {
using core::bench::Clock;
using core::bench::heap_bytes;
using core::bench::load_average_1min;
using core::bench::process_cpu_seconds;
using core::bench::seconds_since;

forest::RdfSettings our_settings(const RdfBenchmarkSettings& b) {
  forest::RdfSettings s;
  s.trees = b.trees;
  s.max_depth = b.max_depth;
  s.candidate_features = b.features;
  s.pixels_per_image = b.pixels_per_image;
  s.min_samples_to_split = b.min_samples_to_split;
  s.min_samples_per_child = 1;
  s.max_scoring_samples = b.max_scoring_samples;
  s.offset_radius_px_m = b.offset_radius_px_m;
  s.unary_fraction = b.unary_fraction;
  s.balance_classes = false;  // RTrees has no class weighting here either
  s.seed = b.seed;
  return s;
}

cv::Mat feature_matrix(const forest::PixelTrainingSet& set, const std::vector<forest::DepthDifferenceFeature>& features) {
  cv::Mat m(static_cast<int>(set.sample_count()), static_cast<int>(features.size()), CV_32F);
#pragma omp parallel for
  for (int s = 0; s < m.rows; ++s) {
    const auto& im = set.images[set.image_of[s]];
    const float d = im.at(set.x_px[s], set.y_px[s]);
    float* row = m.ptr<float>(s);
    for (int k = 0; k < m.cols; ++k) row[k] = forest::depth_difference_mm(features[k], im, set.x_px[s], set.y_px[s], d);
  }
  return m;
}

nlohmann::json accuracy_json(const eval::ConfusionMatrix& m) {
  return {{"mean_class_accuracy", m.mean_class_accuracy()}, {"pixel_accuracy", m.pixel_accuracy()}};
}
}  // namespace

nlohmann::json run_rdf_benchmark(const RdfBenchmarkSettings& b) {
  const forest::RdfSettings s = our_settings(b);
  s.validate("bench settings");
  const datasets::DatasetPack train_pack(b.train_pack), test_pack(b.test_pack);
  const forest::PixelTrainingSet train = forest::build_pixel_training_set(train_pack, s.pixel_sampling(), b.seed);
  const forest::PixelTrainingSet test = forest::build_pixel_training_set(test_pack, s.pixel_sampling(), b.seed + 1);
  if (train.sample_count() == 0 || test.sample_count() == 0) throw core::Error("bench: no labelled pixels in the packs");
  const int C = s.class_count();
  nlohmann::json r;
  r["settings"] = {{"train_pack", b.train_pack.string()}, {"test_pack", b.test_pack.string()}, {"trees", b.trees},
                   {"max_depth", b.max_depth}, {"features", b.features}, {"pixels_per_image", b.pixels_per_image},
                   {"min_samples_to_split", b.min_samples_to_split}, {"offset_radius_px_m", b.offset_radius_px_m},
                   {"unary_fraction", b.unary_fraction}, {"ours_max_scoring_samples", b.max_scoring_samples},
                   {"ours_candidate_thresholds", s.candidate_thresholds},
                   {"seed", b.seed}, {"threads_available", omp_get_max_threads()}};
  r["load_average_1min_at_start"] = load_average_1min();
  r["train_pixels"] = train.sample_count();
  r["test_pixels"] = test.sample_count();

  // --- ours, on one core and on all cores.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  auto t0 = Clock::now();
  double c0 = process_cpu_seconds();
  forest::HandPartForest ours = forest::train_hand_part_forest(train, s);
  r["ours_train_seconds_one_core"] = seconds_since(t0);
  r["ours_train_cpu_seconds_one_core"] = process_cpu_seconds() - c0;
  omp_set_num_threads(threads);
  t0 = Clock::now();
  c0 = process_cpu_seconds();
  ours = forest::train_hand_part_forest(train, s);
  r["ours_train_seconds_all_cores"] = seconds_since(t0);
  r["ours_train_cpu_seconds_all_cores"] = process_cpu_seconds() - c0;
  r["ours_accuracy"] = accuracy_json(eval::score_pixel_samples(ours, test));
  r["ours_depth_reached"] = ours.trees.front().depth();
  const auto ours_path = b.scratch_dir / "hf_bench_ours.h5";
  ours.provenance = core::Provenance{"hf-train bench", core::tool_version(), core::git_revision(), b.seed, r["settings"]};
  forest::save_hand_part_forest(ours_path, ours);
  r["ours_model_file_bytes"] = std::filesystem::file_size(ours_path);
  {
    const std::size_t before = heap_bytes();
    const forest::HandPartForest loaded = forest::load_hand_part_forest(ours_path);
    r["ours_load_heap_bytes"] = static_cast<std::int64_t>(heap_bytes()) - static_cast<std::int64_t>(before);
    r["ours_model_memory_bytes"] = loaded.memory_bytes();
  }
  std::filesystem::remove(ours_path);

  // --- ours at other max_scoring_samples, one core: the subsampling's price in accuracy.
  r["ours_scoring_sample_sweep"] = nlohmann::json::array();
  omp_set_num_threads(1);
  for (int m : b.ours_scoring_sample_sweep) {
    forest::RdfSettings sm = s;
    sm.max_scoring_samples = m;
    t0 = Clock::now();
    c0 = process_cpu_seconds();
    const forest::HandPartForest f = forest::train_hand_part_forest(train, sm);
    const double wall = seconds_since(t0), cpu = process_cpu_seconds() - c0;
    nlohmann::json row = {{"max_scoring_samples", m}, {"train_seconds_one_core", wall}, {"train_cpu_seconds_one_core", cpu},
                          {"accuracy", accuracy_json(eval::score_pixel_samples(f, test))}};
    r["ours_scoring_sample_sweep"].push_back(row);
  }
  // --- ours with more trees, on one core (CPU time) and on all cores (wall time): the forest size
  // at which ours meets the peers' accuracy (the trees are the same on any thread count).
  r["ours_tree_sweep"] = nlohmann::json::array();
  for (int trees : b.ours_tree_sweep) {
    forest::RdfSettings st = s;
    st.trees = trees;
    omp_set_num_threads(1);
    c0 = process_cpu_seconds();
    const forest::HandPartForest f = forest::train_hand_part_forest(train, st);
    const double cpu = process_cpu_seconds() - c0;
    omp_set_num_threads(threads);
    t0 = Clock::now();
    static_cast<void>(forest::train_hand_part_forest(train, st));
    const double wall_all = seconds_since(t0);
    r["ours_tree_sweep"].push_back({{"trees", trees},
                                    {"train_cpu_seconds_one_core", cpu},
                                    {"train_seconds_all_cores", wall_all},
                                    {"accuracy", accuracy_json(eval::score_pixel_samples(f, test))}});
  }
  omp_set_num_threads(threads);

  // --- the peers' precomputed matrix of the same number of random features.
  std::vector<forest::DepthDifferenceFeature> features(b.features);
  core::RandomStream rng = core::RandomStream::derive(b.seed, 0, core::StreamPurpose::kNodeCandidates, 1u << 30);
  for (auto& f : features) f = forest::draw_depth_difference_feature(rng, b.offset_radius_px_m, b.unary_fraction);
  t0 = Clock::now();
  const cv::Mat x_train = feature_matrix(train, features);
  r["opencv_feature_matrix_seconds"] = seconds_since(t0);
  r["peer_feature_matrix_seconds_all_cores"] = r["opencv_feature_matrix_seconds"];
  const cv::Mat x_test = feature_matrix(test, features);
  const std::size_t feature_bytes = features.size() * sizeof(forest::DepthDifferenceFeature);

  // --- OpenCV RTrees, on one core and on all cores (skipped on request: it is the slow peer).
  if (b.opencv) {
    cv::Mat y_train(static_cast<int>(train.sample_count()), 1, CV_32S);
    for (int i = 0; i < y_train.rows; ++i) y_train.at<int>(i) = train.label[i];
    const auto make_rtrees = [&] {
      cv::Ptr<cv::ml::RTrees> rt = cv::ml::RTrees::create();
      rt->setMaxDepth(b.max_depth);
      rt->setMinSampleCount(b.min_samples_to_split);
      rt->setActiveVarCount(b.features);
      rt->setUseSurrogates(false);
      rt->setCVFolds(0);
      rt->setCalculateVarImportance(false);
      rt->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, b.trees, 0));
      return rt;
    };
    const int cv_threads = cv::getNumThreads();
    cv::setNumThreads(1);
    cv::Ptr<cv::ml::RTrees> rt = make_rtrees();
    t0 = Clock::now();
    c0 = process_cpu_seconds();
    rt->train(cv::ml::TrainData::create(x_train, cv::ml::ROW_SAMPLE, y_train));
    r["opencv_train_seconds"] = seconds_since(t0);
    r["opencv_train_cpu_seconds"] = process_cpu_seconds() - c0;
    cv::setNumThreads(threads);
    {
      cv::Ptr<cv::ml::RTrees> rt_all = make_rtrees();
      t0 = Clock::now();
      rt_all->train(cv::ml::TrainData::create(x_train, cv::ml::ROW_SAMPLE, y_train));
      r["opencv_train_seconds_all_cores"] = seconds_since(t0);
    }
    cv::setNumThreads(cv_threads);
    eval::ConfusionMatrix cv_m(C);
    for (int i = 0; i < x_test.rows; ++i) cv_m.add(test.label[i], static_cast<int>(std::lround(rt->predict(x_test.row(i)))));
    r["opencv_accuracy"] = accuracy_json(cv_m);
    const auto cv_path = b.scratch_dir / "hf_bench_opencv.yml";
    rt->save(cv_path.string());
    r["opencv_model_file_bytes"] = std::filesystem::file_size(cv_path) + feature_bytes;
    rt.release();
    {
      const std::size_t before = heap_bytes();
      cv::Ptr<cv::ml::RTrees> loaded = cv::Algorithm::load<cv::ml::RTrees>(cv_path.string());
      r["opencv_load_heap_bytes"] = static_cast<std::int64_t>(heap_bytes()) - static_cast<std::int64_t>(before);
    }
    std::filesystem::remove(cv_path);
  }

  // --- XGBoost hist in random-forest mode, on one thread and on all threads. Every sample's
  // hessian in the one round is 2p(1-p) at p = 1/C (the uniform start), so min_child_weight of one
  // such hessian is ours' one sample per child.
  const std::vector<int> labels(train.label.begin(), train.label.end());
  const auto as_span = [](const cv::Mat& m) { return std::span<const float>(m.ptr<float>(0), m.total()); };
  XgbForestSettings xs;
  xs.trees = b.trees;
  xs.max_depth = b.max_depth;
  xs.subsample = b.xgb_subsample;
  xs.colsample_bynode = b.xgb_colsample_bynode;
  xs.max_bin = b.xgb_max_bin;
  xs.min_child_weight = 0.999 * 2.0 * (1.0 / C) * (1.0 - 1.0 / C) * s.min_samples_per_child;
  xs.seed = b.seed;
  xs.threads = 1;
  const XgbForestRun xgb_one = run_xgboost_forest(xs, as_span(x_train), features.size(), labels, as_span(x_test), C);
  xs.threads = threads;
  const XgbForestRun xgb_all = run_xgboost_forest(xs, as_span(x_train), features.size(), labels, as_span(x_test), C);
  eval::ConfusionMatrix xgb_m(C);
  for (std::size_t i = 0; i < test.sample_count(); ++i) xgb_m.add(test.label[i], xgb_one.predicted[i]);
  r["xgboost_train_seconds_one_core"] = xgb_one.train_seconds;
  r["xgboost_train_cpu_seconds_one_core"] = xgb_one.train_cpu_seconds;
  r["xgboost_train_seconds_all_cores"] = xgb_all.train_seconds;
  r["xgboost_train_cpu_seconds_all_cores"] = xgb_all.train_cpu_seconds;
  r["xgboost_accuracy"] = accuracy_json(xgb_m);
  r["xgboost_trees_grown"] = xgb_one.trees_grown;
  r["xgboost_model_file_bytes"] = xgb_one.model_bytes + feature_bytes;
  r["xgboost_load_heap_bytes"] = xgb_one.load_heap_bytes;
  r["xgboost_pixels_per_cpu_second_one_core_matrix_given"] = test.sample_count() / std::max(1e-9, xgb_one.predict_cpu_seconds);
  r["xgboost_settings"] = {{"tree_method", "hist"}, {"objective", "multi:softprob"}, {"num_parallel_tree", xs.trees},
                           {"learning_rate", 1}, {"rounds", 1}, {"subsample", xs.subsample},
                           {"colsample_bynode", xs.colsample_bynode}, {"max_bin", xs.max_bin},
                           {"min_child_weight", xs.min_child_weight}, {"max_depth", xs.max_depth}};

  // --- ratios against the stronger peer of the same run: CPU time on one core, wall time on all.
  const double ours_one = r["ours_train_cpu_seconds_one_core"].get<double>();
  const double ours_all = r["ours_train_seconds_all_cores"].get<double>();
  const double inf = std::numeric_limits<double>::infinity();
  const double cv_one = b.opencv ? r["opencv_train_cpu_seconds"].get<double>() : inf, xgb_one_s = xgb_one.train_cpu_seconds;
  const double cv_all = b.opencv ? r["opencv_train_seconds_all_cores"].get<double>() : inf, xgb_all_s = xgb_all.train_seconds;
  r["strongest_peer_one_core"] = xgb_one_s <= cv_one ? "xgboost" : "opencv";
  r["strongest_peer_all_cores"] = xgb_all_s <= cv_all ? "xgboost" : "opencv";
  r["train_cpu_time_ratio_strongest_peer_over_ours_one_core"] = std::min(xgb_one_s, cv_one) / ours_one;
  r["train_time_ratio_strongest_peer_over_ours_all_cores"] = std::min(xgb_all_s, cv_all) / ours_all;
  r["train_cpu_time_ratio_xgboost_over_ours_one_core"] = xgb_one_s / ours_one;
  // The sweep's rows against XGBoost: the ratios, and whether the row is at least as accurate
  // (mean per class and pixels both).
  for (auto& row : r["ours_tree_sweep"]) {
    row["xgboost_over_ours_cpu_one_core"] = xgb_one_s / row["train_cpu_seconds_one_core"].get<double>();
    row["xgboost_over_ours_wall_all_cores"] = xgb_all_s / row["train_seconds_all_cores"].get<double>();
    row["at_least_xgboost_accuracy"] =
        row["accuracy"]["mean_class_accuracy"].get<double>() >= r["xgboost_accuracy"]["mean_class_accuracy"].get<double>() &&
        row["accuracy"]["pixel_accuracy"].get<double>() >= r["xgboost_accuracy"]["pixel_accuracy"].get<double>();
  }
  r["train_time_ratio_xgboost_over_ours_all_cores"] = xgb_all_s / ours_all;
  if (b.opencv) {
    r["train_time_ratio_opencv_over_ours_one_core"] =
        r["opencv_train_seconds"].get<double>() / r["ours_train_seconds_one_core"].get<double>();
    r["train_cpu_time_ratio_opencv_over_ours_one_core"] = cv_one / ours_one;
    r["train_time_ratio_opencv_with_matrix_over_ours_one_core"] =
        (r["opencv_train_seconds"].get<double>() + r["opencv_feature_matrix_seconds"].get<double>()) /
        r["ours_train_seconds_one_core"].get<double>();
  }

  // --- inference throughput of ours on one core: every test pixel, batched per image as a
  // labeller meets them (posteriors), with the fastest walk and with the scalar pool of walks.
  omp_set_num_threads(1);
  std::int64_t checksum = 0;  // keeps the labelling from being optimised away
  std::vector<float> batch_post;
  auto label_runs = [&](const forest::HandPartForest& f, std::size_t points) {
    for (std::size_t k = 0; k < points;) {
      std::size_t e = k + 1;
      while (e < points && test.image_of[e] == test.image_of[k]) ++e;
      batch_post.resize((e - k) * C);
      f.posteriors(test.images[test.image_of[k]], test.x_px.data() + k, test.y_px.data() + k, e - k, batch_post.data());
      for (std::size_t i = k; i < e; ++i) checksum += forest::HandPartForest::argmax(batch_post.data() + (i - k) * C, C);
      k = e;
    }
  };
  auto throughput = [&](const forest::HandPartForest& f) {
    t0 = Clock::now();
    const double c = process_cpu_seconds();
    std::uint64_t evals = 0;
    while (seconds_since(t0) < 1.0) {
      label_runs(f, test.sample_count());
      evals += test.sample_count() * f.trees.size();
    }
    return static_cast<double>(evals) / (process_cpu_seconds() - c);
  };
  forest::HandPartForest ours_pool = ours;
  ours_pool.prepare_inference(false);
  r["ours_inference_walk"] = ours.uses_lockstep_walk() ? "16 pixels in lockstep (AVX-512)" : "scalar pool of 16 walks";
  r["ours_pixel_tree_evaluations_per_cpu_second_one_core"] = throughput(ours);
  r["ours_pixels_per_cpu_second_one_core"] =
      r["ours_pixel_tree_evaluations_per_cpu_second_one_core"].get<double>() / static_cast<double>(ours.trees.size());
  r["ours_pixel_tree_evaluations_per_cpu_second_one_core_scalar_pool"] = throughput(ours_pool);

  // --- latency: 1,000 points through 3 trees of depth 20.
  forest::RdfSettings deep = s;
  deep.trees = b.latency_trees;
  deep.max_depth = b.latency_depth;
  deep.min_samples_to_split = 2;
  deep.candidate_features = std::min(b.features, 50);
  omp_set_num_threads(threads);
  const forest::HandPartForest big = forest::train_hand_part_forest(train, deep);
  omp_set_num_threads(1);
  int reached = 0;
  for (const auto& t : big.trees) reached = std::max(reached, t.depth());
  const std::size_t points = std::min<std::size_t>(b.latency_points, test.sample_count());
  // Wall-clock per repetition (CPU time has too coarse a clock for 1 ms); median and best of many.
  auto time_runs = [&](const forest::HandPartForest& f) {
    std::vector<double> runs;
    for (int rep = 0; rep < b.latency_repeats; ++rep) {
      t0 = Clock::now();
      label_runs(f, points);
      runs.push_back(seconds_since(t0));
    }
    std::sort(runs.begin(), runs.end());
    return runs;
  };
  forest::HandPartForest big_pool = big;
  big_pool.prepare_inference(false);
  // Interleaved, so that both see the same machine state.
  std::vector<double> runs, runs_pool;
  for (int round = 0; round < 4; ++round) {
    for (double x : time_runs(big)) runs.push_back(x);
    for (double x : time_runs(big_pool)) runs_pool.push_back(x);
  }
  std::sort(runs.begin(), runs.end());
  std::sort(runs_pool.begin(), runs_pool.end());
  // The same points one pixel at a time (posterior()), the reference the batched call is
  // measured against in the same run.
  std::vector<double> runs_one;
  std::vector<float> one_post(C);
  for (int rep = 0; rep < b.latency_repeats; ++rep) {
    t0 = Clock::now();
    for (std::size_t k = 0; k < points; ++k) {
      big.posterior(test.images[test.image_of[k]], test.x_px[k], test.y_px[k], one_post.data());
      checksum += forest::HandPartForest::argmax(one_post.data(), C);
    }
    runs_one.push_back(seconds_since(t0));
  }
  omp_set_num_threads(threads);
  std::sort(runs_one.begin(), runs_one.end());
  std::sort(runs.begin(), runs.end());
  r["latency_forest"] = {{"trees", b.latency_trees}, {"max_depth_setting", b.latency_depth}, {"depth_reached", reached},
                         {"split_nodes", big.trees.front().split_count()}};
  r["latency_points"] = points;
  r["latency_median_ms_one_core"] = runs[runs.size() / 2] * 1e3;
  r["latency_best_ms_one_core"] = runs.front() * 1e3;
  r["latency_pixel_by_pixel_median_ms_one_core"] = runs_one[runs_one.size() / 2] * 1e3;
  r["latency_scalar_pool_median_ms_one_core"] = runs_pool[runs_pool.size() / 2] * 1e3;
  r["latency_scalar_pool_best_ms_one_core"] = runs_pool.front() * 1e3;
  r["load_average_1min_at_end"] = load_average_1min();
  r["checksum_ignore"] = checksum;
  return r;
}

std::string rdf_benchmark_table(const nlohmann::json& r) {
  std::string o = fmt::format("bench: {} training pixels, {} test pixels, {} tree(s) of depth {}, {} features\n\n",
                              r["train_pixels"].get<std::size_t>(), r["test_pixels"].get<std::size_t>(),
                              r["settings"]["trees"].get<int>(), r["settings"]["max_depth"].get<int>(),
                              r["settings"]["features"].get<int>());
  const auto& st = r["settings"];
  const auto& xs = r["xgboost_settings"];
  const auto d = [&](const char* key) { return r[key].get<double>(); };
  o += fmt::format("  handforge: {} random features drawn per node x {} thresholds from node responses, splits scored on\n"
                   "             at most {} random samples of a node (0: all), all samples partitioned\n",
                   st["features"].get<int>(), st["ours_candidate_thresholds"].get<int>(), st["ours_max_scoring_samples"].get<int>());
  if (!r.contains("opencv_accuracy")) o += "  RTrees:    skipped (--no-opencv)\n";
  else o += fmt::format("  RTrees:    a precomputed matrix of {} random features of the same family, all active per node\n"
                   "             (exact best threshold per feature on all node samples), no surrogates\n",
                   st["features"].get<int>());
  o += fmt::format("  XGBoost:   the same matrix, tree_method=hist ({} bins), random-forest mode: one round, learning rate 1,\n"
                   "             num_parallel_tree {}, subsample {}, colsample_bynode {}, multi:softprob (one tree per class:\n"
                   "             {} trees grown), min_child_weight {:.4f} (one sample's hessian)\n",
                   xs["max_bin"].get<int>(), xs["num_parallel_tree"].get<int>(), xs["subsample"].get<double>(),
                   xs["colsample_bynode"].get<double>(), r["xgboost_trees_grown"].get<int>(), xs["min_child_weight"].get<double>());
  o += fmt::format("  all:       the same pixels, depth {}, {} tree(s); ours and RTrees make nodes below {} samples leaves\n",
                   st["max_depth"].get<int>(), st["trees"].get<int>(), st["min_samples_to_split"].get<int>());
  o += fmt::format("  load average (1 min) at the start: {:.2f} on {} core(s)\n\n", d("load_average_1min_at_start"),
                   st["threads_available"].get<int>());
  // A figure, or "-" where the run has none (RTrees skipped).
  const auto cell = [&](const std::string& key, const char* spec) -> std::string {
    if (!r.contains(key) || r[key].is_null()) return "-";
    return r[key].is_number_float() ? fmt::format(fmt::runtime(spec), r[key].get<double>()) : fmt::format("{}", r[key].get<std::int64_t>());
  };
  const auto row3 = [&](const char* label, const std::string& a, const std::string& c, const std::string& x) {
    o += fmt::format("  {:<34} {:>14} {:>14} {:>14}\n", label, a, c, x);
  };
  const auto pct = [&](const char* who, const char* what) -> std::string {
    return r.contains(who) ? fmt::format("{:.1f}%", 100 * r[who][what].get<double>()) : "-";
  };
  row3("", "handforge", "cv::ml::RTrees", "XGBoost hist");
  row3("train seconds (one core)", cell("ours_train_seconds_one_core", "{:.2f}"), cell("opencv_train_seconds", "{:.2f}"),
       cell("xgboost_train_seconds_one_core", "{:.2f}"));
  row3("train CPU seconds (one core)", cell("ours_train_cpu_seconds_one_core", "{:.2f}"), cell("opencv_train_cpu_seconds", "{:.2f}"),
       cell("xgboost_train_cpu_seconds_one_core", "{:.2f}"));
  row3("train seconds (all cores)", cell("ours_train_seconds_all_cores", "{:.2f}"), cell("opencv_train_seconds_all_cores", "{:.2f}"),
       cell("xgboost_train_seconds_all_cores", "{:.2f}"));
  row3("  + feature matrix seconds (all)", "0.00", cell("peer_feature_matrix_seconds_all_cores", "{:.2f}"),
       cell("peer_feature_matrix_seconds_all_cores", "{:.2f}"));
  row3("mean per-class accuracy", pct("ours_accuracy", "mean_class_accuracy"), pct("opencv_accuracy", "mean_class_accuracy"),
       pct("xgboost_accuracy", "mean_class_accuracy"));
  row3("pixel accuracy", pct("ours_accuracy", "pixel_accuracy"), pct("opencv_accuracy", "pixel_accuracy"),
       pct("xgboost_accuracy", "pixel_accuracy"));
  row3("model file bytes", cell("ours_model_file_bytes", ""), cell("opencv_model_file_bytes", ""), cell("xgboost_model_file_bytes", ""));
  row3("heap bytes after load", cell("ours_load_heap_bytes", ""), cell("opencv_load_heap_bytes", ""), cell("xgboost_load_heap_bytes", ""));
  row3("  of which the model's tables", cell("ours_model_memory_bytes", ""), "-", "-");
  row3("test pixels per CPU second (1 core)", cell("ours_pixels_per_cpu_second_one_core", "{:.3g}"), "-",
       cell("xgboost_pixels_per_cpu_second_one_core_matrix_given", "{:.3g}"));
  o += "    (ours computes its features on the fly; XGBoost's figure has the test matrix given)\n";
  o += "\n  ours at other max_scoring_samples (one core):\n";
  for (const auto& row : r["ours_scoring_sample_sweep"])
    o += fmt::format("    max_scoring_samples {:>7}: {:7.2f} CPU s, mean per-class {:5.1f}%, pixels {:5.1f}%\n",
                     row["max_scoring_samples"].get<int>(), row["train_cpu_seconds_one_core"].get<double>(),
                     100 * row["accuracy"]["mean_class_accuracy"].get<double>(), 100 * row["accuracy"]["pixel_accuracy"].get<double>());
  if (!r["ours_tree_sweep"].empty()) o += "  ours with more trees (one core CPU, all cores wall; XGBoost / ours):\n";
  for (const auto& row : r["ours_tree_sweep"])
    o += fmt::format("    trees {:>3}: {:7.2f} CPU s, {:7.2f} s all cores, mean per-class {:5.1f}%, pixels {:5.1f}%; "
                     "XGBoost / ours {:.2f}x (CPU, one core), {:.2f}x (wall, all cores){}\n",
                     row["trees"].get<int>(), row["train_cpu_seconds_one_core"].get<double>(),
                     row["train_seconds_all_cores"].get<double>(), 100 * row["accuracy"]["mean_class_accuracy"].get<double>(),
                     100 * row["accuracy"]["pixel_accuracy"].get<double>(), row["xgboost_over_ours_cpu_one_core"].get<double>(),
                     row["xgboost_over_ours_wall_all_cores"].get<double>(),
                     row["at_least_xgboost_accuracy"].get<bool>() ? ", at least XGBoost's accuracy" : "");
  o += fmt::format("\n  training-time ratio strongest peer / ours: one core {:.2f}x in CPU time ({}), all cores {:.2f}x in wall time ({})\n",
                   d("train_cpu_time_ratio_strongest_peer_over_ours_one_core"), r["strongest_peer_one_core"].get<std::string>(),
                   d("train_time_ratio_strongest_peer_over_ours_all_cores"), r["strongest_peer_all_cores"].get<std::string>());
  o += fmt::format("  XGBoost / ours: one core {:.2f}x (CPU), all cores {:.2f}x (wall)\n",
                   d("train_cpu_time_ratio_xgboost_over_ours_one_core"), d("train_time_ratio_xgboost_over_ours_all_cores"));
  if (r.contains("train_cpu_time_ratio_opencv_over_ours_one_core"))
    o += fmt::format("  OpenCV / ours (one core): {:.1f}x in CPU time, wall {:.1f}x ({:.1f}x with the feature matrix)\n",
                     d("train_cpu_time_ratio_opencv_over_ours_one_core"), d("train_time_ratio_opencv_over_ours_one_core"),
                     d("train_time_ratio_opencv_with_matrix_over_ours_one_core"));
  o += fmt::format("  inference ({}): {:.3g} pixel-tree evaluations per CPU second on one core (scalar pool: {:.3g})\n",
                   r["ours_inference_walk"].get<std::string>(), d("ours_pixel_tree_evaluations_per_cpu_second_one_core"),
                   d("ours_pixel_tree_evaluations_per_cpu_second_one_core_scalar_pool"));
  o += fmt::format("  1,000 points through {} trees (depth reached {}): median {:.3f} ms, best {:.3f} ms on one core\n",
                   r["latency_forest"]["trees"].get<int>(), r["latency_forest"]["depth_reached"].get<int>(),
                   d("latency_median_ms_one_core"), d("latency_best_ms_one_core"));
  o += fmt::format("  the same points with the scalar pool of walks: median {:.3f} ms, best {:.3f} ms; one pixel at a time: median {:.3f} ms\n",
                   d("latency_scalar_pool_median_ms_one_core"), d("latency_scalar_pool_best_ms_one_core"),
                   d("latency_pixel_by_pixel_median_ms_one_core"));
  o += fmt::format("  load average (1 min) at the end: {:.2f}\n", d("load_average_1min_at_end"));
  return o;
}

}  // namespace hf::train
