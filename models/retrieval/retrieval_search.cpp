#include "models/retrieval/retrieval_search.hpp"

#include "datasets/core/error.hpp"
#include "models/retrieval/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <opencv2/core.hpp>

namespace hf::retrieval {

namespace {
const std::vector<std::pair<SearchStage, std::string>>& stage_table() {
  static const std::vector<std::pair<SearchStage, std::string>> t = {
      {SearchStage::kKdTree, "kdtree"}, {SearchStage::kChamfer, "chamfer"}, {SearchStage::kBlend, "blend"}, {SearchStage::kRefine, "refine"}};
  return t;
}

// Silhouette likelihood of a chamfer distance, relative to the best one's (the common factor
// exp(−c_min² / 2τ²) cancels when weights are normalised, and keeps them from underflowing).
double likelihood(double chamfer_px, double best_px, double tau_px) {
  return std::exp(-(chamfer_px * chamfer_px - best_px * best_px) / (2 * tau_px * tau_px));
}
}  // namespace

SearchStage search_stage(const std::string& name) {
  for (const auto& [s, n] : stage_table())
    if (n == name) return s;
  throw core::Error(fmt::format("unknown search stage '{}' (known: kdtree, chamfer, blend, refine)", name));
}

std::string to_string(SearchStage s) {
  for (const auto& [t, n] : stage_table())
    if (t == s) return n;
  return "?";
}

std::vector<std::string> search_stage_names() {
  std::vector<std::string> v;
  for (const auto& p : stage_table()) v.push_back(p.second);
  return v;
}

nlohmann::json SearchSettings::to_json() const {
  return {{"stage", to_string(stage)},         {"neighbours", neighbours},
          {"rerank_keep", rerank_keep},         {"clusters", clusters},
          {"chamfer_sigma_px", chamfer_sigma_px}, {"temporal_sigma_mm", temporal_sigma_mm},
          {"samples_per_cluster", samples_per_cluster}, {"kernel_mm", kernel_mm},
          {"prior_weight", prior_weight},       {"smooth_weight", smooth_weight},
          {"smooth_sigma_mm", smooth_sigma_mm}, {"lm_iterations", lm_iterations},
          {"appearance_weight", appearance_weight}};
}

void SearchSettings::check(const std::string& who) const {
  auto need = [&](bool ok, const char* name, const char* range) {
    if (!ok) throw core::Error(fmt::format("{}: search setting '{}' must be {}", who, name, range));
  };
  need(neighbours >= 1 && neighbours <= 1000, "neighbours", "in [1, 1000]");
  need(rerank_keep >= 1 && rerank_keep <= neighbours, "rerank_keep", "in [1, neighbours]");
  need(clusters >= 1 && clusters <= rerank_keep, "clusters", "in [1, rerank_keep]");
  need(chamfer_sigma_px > 0 && chamfer_sigma_px <= 100, "chamfer_sigma_px", "in (0, 100]");
  need(temporal_sigma_mm > 0 && temporal_sigma_mm <= 1000, "temporal_sigma_mm", "in (0, 1000]");
  need(samples_per_cluster >= 1 && samples_per_cluster <= 1000, "samples_per_cluster", "in [1, 1000]");
  need(kernel_mm > 0 && kernel_mm <= 1000, "kernel_mm", "in (0, 1000]");
  need(prior_weight >= 0 && prior_weight <= 1e6, "prior_weight", "in [0, 1e6]");
  need(smooth_weight >= 0 && smooth_weight <= 1e6, "smooth_weight", "in [0, 1e6]");
  need(smooth_sigma_mm > 0 && smooth_sigma_mm <= 1000, "smooth_sigma_mm", "in (0, 1000]");
  need(appearance_weight >= 0 && appearance_weight <= 1000, "appearance_weight", "in [0, 1000]");
  need(lm_iterations >= 0 && lm_iterations <= 1000, "lm_iterations", "in [0, 1000]");
}

double pose_distance_sq(const Eigen::Ref<const Eigen::VectorXf>& a, const Eigen::Ref<const Eigen::VectorXf>& b) {
  return static_cast<double>((a - b).squaredNorm()) / (static_cast<double>(a.size()) / 3);
}

RetrievalTracker::RetrievalTracker(const RetrievalDatabase& db, const SearchIndex& index, SearchSettings settings,
                                   DistanceTransformFunction transform)
    : db_(db), index_(index), s_(settings), transform_(transform) {
  s_.check("retrieval search");
}

void RetrievalTracker::reset() {
  previous_.reset();
  before_previous_.reset();
}

SearchResult RetrievalTracker::track(const datasets::Frame& frame) {
  if (frame.camera.y_up != db_.camera.y_up)
    throw core::Error(fmt::format("frame {}: its camera's xyz is {} but the database's ({}) is {}", frame.id, frame.camera.y_up ? "y-up" : "y-down",
                                  db_.camera.name, db_.camera.y_up ? "y-up" : "y-down"));
  const std::vector<std::uint8_t> mask = segmentation::hand_region(frame, db_.segmentation);
  const std::optional<NormalisedQuery> q = normalise_hand(frame, mask, db_.tiny);
  if (!q) {
    reset();  // the hand left: the next frame it is back in starts afresh
    return {};
  }
  return search(*q);
}

std::vector<RetrievalTracker::Ranked> RetrievalTracker::rerank(const std::vector<Neighbour>& neighbours,
                                                               std::span<const std::uint16_t> pixels, const DistanceImage& distance) const {
  std::vector<Ranked> r;
  r.reserve(neighbours.size());
  for (const Neighbour& n : neighbours) {
    const std::uint32_t entry = db_.small_entries[n.index];
    const float c = 0.5f * (directed_chamfer(pixels, index_.small_distances[n.index]) + directed_chamfer(index_.small_edge_pixels[n.index], distance));
    const float rms = std::sqrt(n.distance_sq / kTinyPixels);
    r.push_back({entry, c, c + static_cast<float>(s_.appearance_weight) * rms});
  }
  std::stable_sort(r.begin(), r.end(), [](const Ranked& a, const Ranked& b) { return a.score < b.score; });
  return r;
}

double RetrievalTracker::temporal_weight(const Eigen::Ref<const Eigen::VectorXf>& q) const {
  if (!previous_) return 1.0;
  return std::exp(-pose_distance_sq(q, *previous_) / (2 * s_.temporal_sigma_mm * s_.temporal_sigma_mm));
}

void RetrievalTracker::remember(const Eigen::VectorXf& pose) {
  before_previous_ = previous_;
  previous_ = pose;
}

SearchResult RetrievalTracker::search(const NormalisedQuery& query) {
  SearchResult out;
  out.hand = true;
  out.centre_mm = query.centre_mm;
  // Stage 1: the kd-tree over the small database's PCA-reduced tiny images.
  const Eigen::VectorXf c = db_.image_pca.project(tiny_vector(query.tiny.data()));
  const std::vector<Neighbour> nn = index_.small_tree->nearest(c.data(), s_.neighbours);
  out.best_small = nn.front().index;
  if (s_.stage == SearchStage::kKdTree) {
    out.pose_mm = db_.joints_of(db_.small_entries[nn.front().index]);
    remember(out.pose_mm);
    return out;
  }
  // Stage 2: chamfer re-ranking (thesis §4.2).
  const DistanceImage qdt = transform_ ? transform_(query.edges) : distance_transform(query.edges);
  const std::vector<std::uint16_t> qpixels = edge_pixels(query.edges);
  const std::vector<Ranked> ranked = rerank(nn, qpixels, qdt);
  out.best_chamfer_px = ranked.front().chamfer_px;
  if (s_.stage == SearchStage::kChamfer) {
    out.pose_mm = db_.joints_of(ranked.front().entry);
    remember(out.pose_mm);
    return out;
  }
  // Stage 3: k-means on the PCA-reduced poses of the best R, blended per cluster, temporal weights (§5.2).
  const int R = std::min<int>(s_.rerank_keep, static_cast<int>(ranked.size()));
  const int M = std::min(s_.clusters, R);
  const double best = ranked.front().score;
  const int P = db_.pose_pca.dimension();
  cv::Mat points(R, P, CV_32F);
  std::vector<double> w(R);
  for (int i = 0; i < R; ++i) {
    const auto row = index_.pose_coordinates.row(ranked[i].entry);
    for (int k = 0; k < P; ++k) points.at<float>(i, k) = row(k);
    w[i] = likelihood(ranked[i].score, best, s_.chamfer_sigma_px);
  }
  // Initial labels without randomness: centres by farthest-point order from the best match.
  std::vector<int> seeds = {0};
  std::vector<double> far(R, 1e300);
  while (static_cast<int>(seeds.size()) < M) {
    int next = 0;
    double d_best = -1;
    for (int i = 0; i < R; ++i) {
      far[i] = std::min(far[i], static_cast<double>(cv::norm(points.row(i), points.row(seeds.back()), cv::NORM_L2SQR)));
      if (far[i] > d_best) d_best = far[i], next = i;
    }
    seeds.push_back(next);
  }
  cv::Mat labels(R, 1, CV_32S);
  for (int i = 0; i < R; ++i) {
    int lab = 0;
    double d_min = 1e300;
    for (int m = 0; m < M; ++m) {
      const double d = cv::norm(points.row(i), points.row(seeds[m]), cv::NORM_L2SQR);
      if (d < d_min) d_min = d, lab = m;
    }
    labels.at<int>(i) = lab;
  }
  if (M > 1) {
    cv::Mat centres;
    cv::theRNG().state = 0x9E3779B97F4A7C15ull;  // kmeans draws only to refill an empty cluster
    cv::kmeans(points, M, labels, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-3), 1,
               cv::KMEANS_USE_INITIAL_LABELS, centres);
  }
  const int D = 3 * db_.joint_count;
  std::vector<Eigen::VectorXf> blended(M, Eigen::VectorXf::Zero(D));
  std::vector<double> mass(M, 0.0);
  for (int i = 0; i < R; ++i) {
    const int m = labels.at<int>(i);
    blended[m] += static_cast<float>(w[i]) * db_.joints_of(ranked[i].entry);
    mass[m] += w[i];
  }
  int chosen = -1;
  double chosen_score = -1;
  for (int m = 0; m < M; ++m) {
    if (mass[m] <= 0) continue;
    blended[m] /= static_cast<float>(mass[m]);
    const double score = mass[m] * temporal_weight(blended[m]);
    if (score > chosen_score) chosen_score = score, chosen = m;
  }
  if (chosen < 0) chosen = labels.at<int>(0);
  if (s_.stage == SearchStage::kBlend) {
    out.pose_mm = blended[chosen];
    remember(out.pose_mm);
    return out;
  }
  // Stage 4: samples of the large database around each cluster, importance weights (§5.3), LM on
  // the kernel prior and the smoothness.
  std::map<std::uint32_t, double> sample_weight;  // entry → weight, in entry order
  std::vector<std::pair<std::uint32_t, float>> sampled;
  for (int m = 0; m < M; ++m) {
    if (mass[m] <= 0) continue;
    const Eigen::VectorXf pc = db_.pose_pca.project(blended[m]);
    for (const Neighbour& n : index_.pose_tree->nearest(pc.data(), s_.samples_per_cluster)) {
      if (sample_weight.count(n.index)) continue;
      const EdgeImage e = db_.edges_of(n.index);
      const float ch = transform_ ? chamfer_distance(query.edges, qdt, e, transform_(e)) : chamfer_to_candidate(qpixels, qdt, e);
      sample_weight[n.index] = 0;
      sampled.emplace_back(n.index, ch);
    }
  }
  float sample_best = sampled.empty() ? 0.0f : sampled.front().second;
  for (const auto& [e, ch] : sampled) sample_best = std::min(sample_best, ch);
  double total = 0;
  for (const auto& [e, ch] : sampled) {
    const double wt = likelihood(ch, sample_best, s_.chamfer_sigma_px) * temporal_weight(db_.joints_of(e));
    sample_weight[e] = wt;
    total += wt;
  }
  out.samples = sampled.size();
  std::vector<std::pair<Eigen::VectorXd, double>> prior;  // (q_s, normalised w_s)
  if (total > 0)
    for (const auto& [e, wt] : sample_weight)
      if (wt > 0) prior.emplace_back(db_.joints_of(e).cast<double>(), wt / total);
  // Smoothness against each of the previous two frames (not their constant-velocity extrapolation,
  // which feeds its own errors forward and drifts): the target stays within what was seen.
  std::vector<Eigen::VectorXd> earlier;
  if (previous_) earlier.push_back(previous_->cast<double>());
  if (before_previous_) earlier.push_back(before_previous_->cast<double>());
  const double J3 = static_cast<double>(D) / 3;  // joints: |q − q'|² is per joint
  const double h2 = s_.kernel_mm * s_.kernel_mm;
  const ResidualFunction residuals = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r, Eigen::MatrixXd& jac) {
    const Eigen::Index n_prior = static_cast<Eigen::Index>(prior.size());
    r.resize(n_prior + static_cast<Eigen::Index>(earlier.size()) * D);
    jac.setZero(r.size(), D);
    for (Eigen::Index s = 0; s < n_prior; ++s) {
      const Eigen::VectorXd d = q - prior[s].first;
      const double a = std::sqrt(2 * s_.prior_weight * prior[s].second);  // ½‖r‖² = E
      const double k = std::exp(-d.squaredNorm() / J3 / (2 * h2));
      const double one_minus = std::max(0.0, 1 - k);
      r(s) = a * std::sqrt(one_minus);
      if (one_minus > 1e-12) jac.row(s) = (a * k / (2 * h2 * J3 * std::sqrt(one_minus))) * d.transpose();
    }
    const double b = std::sqrt(2 * s_.smooth_weight / J3) / s_.smooth_sigma_mm;
    for (std::size_t t = 0; t < earlier.size(); ++t) {
      const Eigen::Index row = n_prior + static_cast<Eigen::Index>(t) * D;
      r.segment(row, D) = b * (q - earlier[t]);
      jac.block(row, 0, D, D).diagonal().setConstant(b);
    }
  };
  Eigen::VectorXd q0 = blended[chosen].cast<double>();
  if (!prior.empty() || !earlier.empty()) q0 = levenberg_marquardt(residuals, q0, s_.lm_iterations).x;
  out.pose_mm = q0.cast<float>();
  remember(out.pose_mm);
  return out;
}

}  // namespace hf::retrieval
