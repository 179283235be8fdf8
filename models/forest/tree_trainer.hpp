#pragma once
// The one training loop of every handforge forest: level-wise (breadth-first) growth of one tree.
//
// Per level, in this order:
//   1. every open node either stops (TerminationRule) or draws its candidates: `candidate_features`
//      features from the node's own random stream (seed, tree, node id), and per feature up to
//      `candidate_thresholds` thresholds taken from the responses of randomly chosen node samples;
//   2. each node's samples are cut into jobs of at most `chunk_samples` samples; a job evaluates all
//      the node's candidates on its samples (sample-major, so one pixel's probes stay in cache) and
//      bins each response between that candidate's sorted thresholds into Statistics. All jobs of a
//      batch run in one OpenMP loop (parallel over nodes and samples); the bins of a (node,
//      candidate) pair are merged in chunk order, in parallel over pairs;
//   3. prefix/suffix merges of the bins give the left/right statistics of every threshold; the best
//      gain wins (ties: lowest candidate, then lowest threshold), and the TerminationRule accepts
//      the split or turns the node into a leaf;
//   4. accepted nodes partition their sample range stably (parallel over nodes) and open two
//      children at the next depth.
// Random draws depend only on (seed, tree, node id) and sums are merged in a fixed order, so the
// tree is the same on any number of threads. Working memory is the sample index array (twice), the
// bins of one batch (bounded by `max_jobs_per_batch`) and the statistics of one level; it is
// reported in TrainedTree::peak_working_bytes.
#include "datasets/progress.hpp"
#include "models/forest/random_stream.hpp"
#include "models/forest/termination_rule.hpp"
#include "models/forest/training_context.hpp"
#include "models/forest/tree_table.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace hf::forest {

struct TreeTrainerSettings {
  TerminationRule stop;
  int candidate_features = 200;   // features drawn per node
  int candidate_thresholds = 10;  // thresholds tried per feature
  std::uint32_t chunk_samples = 4096;
  std::size_t max_jobs_per_batch = 4096;
  std::size_t max_bins_per_batch = std::size_t{1} << 18;  // bounds the bin memory of one batch
  std::uint64_t seed = 0;
};

// What happened at one depth of one tree.
struct LevelMetrics {
  int depth = 0;
  std::uint64_t nodes = 0, splits = 0, leaves = 0, samples = 0;
  double mean_impurity = 0;  // sample-weighted impurity of the nodes at this depth
  double mean_gain = 0;      // mean gain of the accepted splits at this depth
};

template <typename Feature, typename Stats>
struct TrainedTree {
  TreeTable<Feature> table;
  std::vector<Stats> leaf_statistics;  // indexed by tree-local leaf
  std::vector<LevelMetrics> levels;
  std::size_t peak_working_bytes = 0;
};

namespace detail {

template <typename Feature, typename Stats>
struct OpenNode {
  NodeRef parent = -1;  // split node whose child this is (-1: the root)
  bool is_left = false;
  std::uint32_t begin = 0, end = 0;
  std::uint64_t id = 0;
  Stats stats;
};

template <typename Feature>
struct Candidate {
  Feature feature;
  std::vector<float> thresholds;  // ascending, unique
};

struct Job {
  std::uint32_t pair = 0;         // index into the batch's (node, candidate) pairs
  std::uint32_t begin = 0, end = 0;
  std::size_t bins_offset = 0;    // first bin of this job in the batch buffer
};

struct BestSplit {
  double gain = -std::numeric_limits<double>::infinity();
  int candidate = -1;
  float threshold = 0;
  std::uint64_t left = 0, right = 0;
};

}  // namespace detail

template <TrainingContext C>
TrainedTree<typename C::Feature, typename C::Statistics> train_tree(const C& ctx, std::vector<std::uint32_t> samples,
                                                                    const TreeTrainerSettings& settings,
                                                                    std::uint64_t tree_index,
                                                                    Progress* progress = nullptr) {
  using Feature = typename C::Feature;
  using Stats = typename C::Statistics;
  using Open = detail::OpenNode<Feature, Stats>;
  TrainedTree<Feature, Stats> out;
  auto& table = out.table;
  std::vector<std::uint32_t> scratch(samples.size());
  std::vector<Open> frontier(1);
  frontier[0].begin = 0;
  frontier[0].end = static_cast<std::uint32_t>(samples.size());
  frontier[0].stats = ctx.empty_statistics();
  for (std::uint32_t s : samples) ctx.accumulate(frontier[0].stats, s);
  std::uint64_t next_id = 1;
  const int K = std::max(1, settings.candidate_features);
  const int T = std::max(1, settings.candidate_thresholds);
  std::vector<Stats> bins;

  auto link = [&](const Open& n, NodeRef ref) {
    if (n.parent < 0)
      table.root = ref;
    else
      (n.is_left ? table.left : table.right)[n.parent] = ref;
  };

  for (int depth = 0; !frontier.empty(); ++depth) {
    LevelMetrics level;
    level.depth = depth;
    level.nodes = frontier.size();
    double impurity_sum = 0, gain_sum = 0;
    for (const Open& n : frontier) {
      level.samples += n.end - n.begin;
      impurity_sum += ctx.impurity(n.stats) * static_cast<double>(n.end - n.begin);
    }
    level.mean_impurity = level.samples ? impurity_sum / static_cast<double>(level.samples) : 0.0;

    // 1. Candidates per splitting node, from the node's own stream (parallel over nodes).
    std::vector<int> splitting;
    for (int i = 0; i < static_cast<int>(frontier.size()); ++i)
      if (!settings.stop.stop_before_split(depth, frontier[i].end - frontier[i].begin) && ctx.impurity(frontier[i].stats) > 0)
        splitting.push_back(i);
    std::vector<std::vector<detail::Candidate<Feature>>> candidates(splitting.size());
#pragma omp parallel for schedule(dynamic)
    for (int si = 0; si < static_cast<int>(splitting.size()); ++si) {
      const Open& n = frontier[splitting[si]];
      RandomStream rng = RandomStream::derive(settings.seed, tree_index, StreamPurpose::kNodeCandidates, n.id);
      const std::uint32_t count = n.end - n.begin;
      auto& cands = candidates[si];
      cands.resize(K);
      for (auto& c : cands) {
        c.feature = ctx.draw_feature(rng);
        c.thresholds.resize(T);
        for (float& t : c.thresholds) t = ctx.response(c.feature, samples[n.begin + rng.below(count)]);
        std::sort(c.thresholds.begin(), c.thresholds.end());
        c.thresholds.erase(std::unique(c.thresholds.begin(), c.thresholds.end()), c.thresholds.end());
      }
    }

    // 2-3. Score all (node, candidate) pairs, in batches of whole nodes of bounded memory. A job is
    // one chunk of one node's samples and evaluates every candidate of the node on it, sample by
    // sample: the K features of one pixel probe the same neighbourhood of the same image, which
    // stays in cache, whereas one candidate at a time over the node walks every image K times.
    // Bins of candidate k of node si start at bin_offset[si][k] within each job's block.
    std::vector<std::vector<std::uint32_t>> bin_offset(splitting.size());
    std::vector<std::size_t> node_bins(splitting.size());
    for (std::size_t si = 0; si < splitting.size(); ++si) {
      bin_offset[si].resize(K + 1);
      std::uint32_t o = 0;
      for (int k = 0; k < K; ++k)
        bin_offset[si][k] = o, o += static_cast<std::uint32_t>(candidates[si][k].thresholds.size() + 1);
      bin_offset[si][K] = o;
      node_bins[si] = o;
    }
    std::vector<detail::BestSplit> best(splitting.size());
    std::size_t node_begin = 0;
    while (node_begin < splitting.size()) {
      std::vector<detail::Job> jobs;            // Job::pair holds the node's index in `splitting`
      std::vector<std::size_t> node_first_job;  // per node of the batch, plus one past the end
      std::size_t bins_needed = 0, node_end = node_begin;
      while (node_end < splitting.size() &&
             (jobs.empty() || (jobs.size() < settings.max_jobs_per_batch && bins_needed < settings.max_bins_per_batch))) {
        const Open& n = frontier[splitting[node_end]];
        node_first_job.push_back(jobs.size());
        for (std::uint32_t b = n.begin; b < n.end; b += settings.chunk_samples) {
          jobs.push_back({static_cast<std::uint32_t>(node_end), b, std::min(n.end, b + settings.chunk_samples), bins_needed});
          bins_needed += node_bins[node_end];
        }
        ++node_end;
      }
      node_first_job.push_back(jobs.size());
      if (bins.size() < bins_needed) bins.resize(bins_needed, ctx.empty_statistics());
      out.peak_working_bytes = std::max(out.peak_working_bytes, bins.size() * sizeof(Stats));

#pragma omp parallel for schedule(dynamic)
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        const detail::Job& job = jobs[j];
        const auto& cands = candidates[job.pair];
        const std::uint32_t* offsets = bin_offset[job.pair].data();
        Stats* b = bins.data() + job.bins_offset;
        for (std::size_t k = 0; k < node_bins[job.pair]; ++k) b[k].clear();
        for (std::uint32_t i = job.begin; i < job.end; ++i) {
          const std::uint32_t s = samples[i];
          for (int k = 0; k < K; ++k) {
            const auto& cand = cands[k];
            const float r = ctx.response(cand.feature, s);
            // bin = number of thresholds <= r; threshold k sends bins 0..k to the left. Counted without
            // branches: a binary search over a dozen thresholds mispredicts on almost every sample.
            std::uint32_t bin = 0;
            for (const float t : cand.thresholds) bin += t <= r;
            ctx.accumulate(b[offsets[k] + bin], s);
          }
        }
      }

      // Threshold sweep per pair: left grows bin by bin; right is the parent minus left when the
      // statistics can subtract exactly (integer counts), else a suffix merge.
      constexpr bool kSubtract = requires(Stats a, const Stats& o) { a.subtract(o); };
      const std::size_t pairs = (node_end - node_begin) * static_cast<std::size_t>(K);
      std::vector<detail::BestSplit> pair_best(pairs);
#pragma omp parallel
      {
        std::vector<Stats> merged, suffix;  // per thread, reused across pairs
#pragma omp for schedule(dynamic, 16)
        for (std::size_t p = 0; p < pairs; ++p) {
          const std::size_t si = node_begin + p / K;
          const int k = static_cast<int>(p % K);
          const Open& n = frontier[splitting[si]];
          const auto& cand = candidates[si][k];
          const std::size_t nb = cand.thresholds.size() + 1;
          const std::size_t j0 = node_first_job[si - node_begin], j1 = node_first_job[si - node_begin + 1];
          const Stats* bin = bins.data() + jobs[j0].bins_offset + bin_offset[si][k];
          if (j1 - j0 > 1) {  // several chunks: merge their bins in chunk order
            merged.assign(bin, bin + nb);
            for (std::size_t j = j0 + 1; j < j1; ++j) {
              const Stats* src = bins.data() + jobs[j].bins_offset + bin_offset[si][k];
              for (std::size_t q = 0; q < nb; ++q) merged[q].merge(src[q]);
            }
            bin = merged.data();
          }
          if constexpr (!kSubtract) {
            suffix.assign(nb, ctx.empty_statistics());
            for (std::size_t q = nb - 1; q-- > 0;) {
              suffix[q] = suffix[q + 1];
              suffix[q].merge(bin[q + 1]);
            }
          }
          Stats left = ctx.empty_statistics(), right = n.stats;
          detail::BestSplit& pb = pair_best[p];
          for (std::size_t q = 0; q + 1 < nb; ++q) {
            left.merge(bin[q]);
            if constexpr (kSubtract) right.subtract(bin[q]);
            if (q > 0 && bin[q].sample_count() == 0) continue;  // the same partition as threshold q-1
            const Stats* r = &right;
            if constexpr (!kSubtract) r = &suffix[q];
            const std::uint64_t nl = left.sample_count(), nr = r->sample_count();
            if (nl == 0 || nr == 0) continue;
            const double g = ctx.gain(n.stats, left, *r);
            if (g > pb.gain) pb = {g, k, cand.thresholds[q], nl, nr};
          }
        }
      }
      for (std::size_t p = 0; p < pairs; ++p) {
        detail::BestSplit& nb = best[node_begin + p / K];
        if (pair_best[p].gain > nb.gain) nb = pair_best[p];  // strict: the lower candidate wins ties
      }
      node_begin = node_end;
    }

    // 4. Split or stop; partition accepted nodes and open their children.
    std::vector<int> split_of(frontier.size(), -1);
    for (std::size_t si = 0; si < splitting.size(); ++si)
      if (best[si].candidate >= 0 && settings.stop.accept(best[si].gain, best[si].left, best[si].right))
        split_of[splitting[si]] = static_cast<int>(si);
    std::vector<Open> next;
    std::vector<NodeRef> split_index(frontier.size(), -1);
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      Open& n = frontier[i];
      if (split_of[i] < 0) {
        link(n, leaf_ref(static_cast<std::int32_t>(out.leaf_statistics.size())));
        out.leaf_statistics.push_back(n.stats);
        ++level.leaves;
        continue;
      }
      const auto& b = best[split_of[i]];
      const NodeRef s = table.add_split(candidates[split_of[i]][b.candidate].feature, b.threshold);
      link(n, s);
      split_index[i] = s;
      ++level.splits;
      gain_sum += b.gain;
    }
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      if (split_index[i] < 0) continue;
      const Open& n = frontier[i];
      const std::uint32_t mid = n.begin + static_cast<std::uint32_t>(best[split_of[i]].left);
      Open l{split_index[i], true, n.begin, mid, next_id++, ctx.empty_statistics()};
      Open r{split_index[i], false, mid, n.end, next_id++, ctx.empty_statistics()};
      next.push_back(std::move(l));
      next.push_back(std::move(r));
    }
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      if (split_index[i] < 0) continue;
      const Open& n = frontier[i];
      const auto& b = best[split_of[i]];
      const Feature& f = candidates[split_of[i]][b.candidate].feature;
      std::uint32_t li = n.begin, ri = n.begin + static_cast<std::uint32_t>(b.left);
      for (std::uint32_t k = n.begin; k < n.end; ++k) {
        const std::uint32_t s = samples[k];
        scratch[ctx.response(f, s) < b.threshold ? li++ : ri++] = s;
      }
      std::copy(scratch.begin() + n.begin, scratch.begin() + n.end, samples.begin() + n.begin);
    }
    // Child statistics, accumulated in sample order (parallel over children).
#pragma omp parallel for schedule(dynamic)
    for (std::size_t c = 0; c < next.size(); ++c)
      for (std::uint32_t k = next[c].begin; k < next[c].end; ++k) ctx.accumulate(next[c].stats, samples[k]);

    level.mean_gain = level.splits ? gain_sum / static_cast<double>(level.splits) : 0.0;
    out.levels.push_back(level);
    out.peak_working_bytes = std::max(out.peak_working_bytes, bins.size() * sizeof(Stats) +
                                                                  2 * samples.size() * sizeof(std::uint32_t) +
                                                                  (frontier.size() + next.size()) * sizeof(Open));
    frontier = std::move(next);
    if (progress) progress->tick();
  }
  table.leaf_count = static_cast<std::int32_t>(out.leaf_statistics.size());
  return out;
}

}  // namespace hf::forest
