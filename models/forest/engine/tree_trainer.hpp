#pragma once
// The one training loop of every handforge forest: level-wise (breadth-first) growth of one tree.
//
// Per level, in this order:
//   1. every open node either stops (TerminationRule) or draws its candidates: `candidate_features`
//      features from the node's own random stream (seed, tree, node id), and per feature up to
//      `candidate_thresholds` thresholds taken from the responses of randomly chosen node samples;
//      a node with more than `max_scoring_samples` samples scores its candidates on that many of
//      them, drawn from its own stream (Shotton et al. 2011; Criminisi et al. 2012);
//   2. jobs of one node and a block of its candidates (several blocks per node near the root, one
//      per node deep down; all in one OpenMP loop) evaluate each candidate on blocks of
//      `chunk_samples` scoring samples into a response buffer, then bin the responses between the
//      candidate's sorted thresholds into its own Statistics, each in a tight loop;
//   3. prefix merges and parent-minus-left (or suffix merges) of the bins give the left/right
//      statistics of every threshold; the best gain wins (ties: lowest candidate, then lowest
//      threshold), and the TerminationRule accepts the split or turns the node into a leaf;
//   4. accepted nodes partition all their samples stably (parallel over nodes) and open two
//      children at the next depth.
// Random draws depend only on (seed, tree, node id), each (node, candidate) pair is counted by one
// job in sample order, and integer statistics merge exactly, so the tree is the same on any number
// of threads. Working memory is the sample index array (twice), the scoring subsets of one level,
// the bins of one batch (bounded by `max_bins_per_batch`), one response buffer per thread and the
// statistics of one level; it is reported in TrainedTree::peak_working_bytes.
#include "datasets/core/progress.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/forest/engine/termination_rule.hpp"
#include "models/forest/engine/threshold_bins.hpp"
#include "models/forest/engine/training_context.hpp"
#include "models/forest/engine/tree_table.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <omp.h>
#include <vector>

namespace hf::forest {

struct TreeTrainerSettings {
  TerminationRule stop;
  int candidate_features = 200;   // features drawn per node
  int candidate_thresholds = 10;  // thresholds tried per feature
  // Samples a node scores its candidates on (0: all of them); larger nodes score a random subset
  // of this size and then partition all their samples by the winning split.
  std::uint32_t max_scoring_samples = 0;
  std::uint32_t chunk_samples = 1024;  // samples per response block (a few images' worth)
  // Sample-candidate evaluations a job aims at: a node with more work is cut into several
  // candidate blocks, so that the top levels (one or few nodes) keep every thread busy.
  std::uint64_t evaluations_per_job = std::uint64_t{1} << 19;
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

// Loops with less work than this (sample evaluations or so) run on the calling thread: a parallel
// region costs a barrier, which on a loaded machine can wait a whole scheduler time slice. Which
// thread runs what never changes the result.
inline constexpr std::size_t kParallelWork = std::size_t{1} << 15;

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
  std::uint32_t pair = 0;         // the node's index among the level's splitting nodes
  std::uint32_t begin = 0, end = 0;  // its block of candidates
  std::size_t bins_offset = 0;    // the node's first bin in the batch buffer
};

template <typename C>
struct BlockType {
  using type = int;  // unused placeholder for contexts without BlockResponses
};
template <BlockResponses C>
struct BlockType<C> {
  using type = typename C::SampleBlock;
};
template <typename C>
using BlockOf = typename BlockType<C>::type;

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
  using detail::kParallelWork;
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
      table.set_child(n.parent, n.is_left, ref);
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
#pragma omp parallel for schedule(dynamic) if (splitting.size() * static_cast<std::size_t>(K * T) >= kParallelWork)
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

    // Scoring samples per node: all of them, or at large nodes at most max_scoring_samples drawn
    // without replacement from the node's own stream (Knuth's selection sampling, Algorithm S,
    // which keeps them in sample order, i.e. grouped by image). Shotton et al. (CVPR 2011, Sec. 3)
    // and Criminisi et al. (2012, Sec. 2.3) score splits on such a subset and then partition all
    // samples by the winner; the gain is taken on the subset's own statistics.
    const std::uint32_t M = settings.max_scoring_samples;
    std::vector<const std::uint32_t*> score_ptr(splitting.size());
    std::vector<std::uint32_t> score_n(splitting.size());
    std::vector<std::size_t> subsample_at(splitting.size(), 0);
    std::size_t subsample_total = 0;
    for (std::size_t si = 0; si < splitting.size(); ++si) {
      const Open& n = frontier[splitting[si]];
      const std::uint32_t count = n.end - n.begin;
      score_n[si] = (M > 0 && count > M) ? M : count;
      subsample_at[si] = subsample_total;
      if (score_n[si] < count) subsample_total += score_n[si];
    }
    std::vector<std::uint32_t> subsample(subsample_total);
    std::vector<Stats> score_stats(splitting.size());
#pragma omp parallel for schedule(dynamic) if (subsample_total >= kParallelWork)
    for (int si = 0; si < static_cast<int>(splitting.size()); ++si) {
      const Open& n = frontier[splitting[si]];
      const std::uint32_t count = n.end - n.begin, m = score_n[si];
      if (m == count) {
        score_ptr[si] = samples.data() + n.begin;
        score_stats[si] = n.stats;
        continue;
      }
      RandomStream rng = RandomStream::derive(settings.seed, tree_index, StreamPurpose::kNodeSubsample, n.id);
      std::uint32_t* dst = subsample.data() + subsample_at[si];
      std::uint32_t taken = 0;
      for (std::uint32_t i = 0; i < count && taken < m; ++i)
        if (rng.below(count - i) < m - taken) dst[taken++] = samples[n.begin + i];
      score_ptr[si] = dst;
      score_stats[si] = ctx.empty_statistics();
      for (std::uint32_t i = 0; i < m; ++i) ctx.accumulate(score_stats[si], dst[i]);
    }

    // 2-3. Score all (node, candidate) pairs, in batches of whole nodes of bounded bin memory. A job
    // is one node and a block of its candidates, over all the node's scoring samples; it owns the
    // bins of its candidates, so no merging is needed and the counts do not depend on the thread
    // that ran the job. Large nodes are cut into several candidate blocks (parallel over the
    // features of a node near the root), small nodes make one job each (parallel over nodes deep
    // down). Within a job the samples are taken in blocks of chunk_samples, which run in image
    // order (a block covers a few images, whose probes stay in cache); per candidate, one tight loop
    // evaluates it on the block into a response buffer (inside the context when it offers
    // BatchResponses), and a second bins the responses between the sorted thresholds into the
    // candidate's few Statistics, which stay in L1.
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
    const std::uint32_t chunk = std::max<std::uint32_t>(1, settings.chunk_samples);
    std::vector<detail::BestSplit> best(splitting.size());
    std::size_t node_begin = 0;
    while (node_begin < splitting.size()) {
      std::vector<detail::Job> jobs;          // Job::pair: node index in `splitting`; begin/end: candidates
      std::vector<std::size_t> node_base;     // per node of the batch: its first bin in the batch buffer
      std::size_t bins_needed = 0, node_end = node_begin;
      while (node_end < splitting.size() &&
             (jobs.empty() || (jobs.size() < settings.max_jobs_per_batch && bins_needed < settings.max_bins_per_batch))) {
        const std::uint64_t work = static_cast<std::uint64_t>(score_n[node_end]) * static_cast<std::uint64_t>(K);
        const std::uint64_t blocks =
            std::clamp<std::uint64_t>((work + settings.evaluations_per_job - 1) / std::max<std::uint64_t>(1, settings.evaluations_per_job),
                                      1, static_cast<std::uint64_t>(K));
        const std::uint32_t per_block = static_cast<std::uint32_t>((K + blocks - 1) / blocks);
        for (std::uint32_t k0 = 0; k0 < static_cast<std::uint32_t>(K); k0 += per_block)
          jobs.push_back({static_cast<std::uint32_t>(node_end), k0, std::min<std::uint32_t>(K, k0 + per_block), bins_needed});
        node_base.push_back(bins_needed);
        bins_needed += node_bins[node_end];
        ++node_end;
      }
      if (bins.size() < bins_needed) bins.resize(bins_needed, ctx.empty_statistics());
      std::uint64_t batch_work = 0;
      for (std::size_t si = node_begin; si < node_end; ++si) batch_work += static_cast<std::uint64_t>(score_n[si]) * K;

      std::size_t response_bytes = 0;
#pragma omp parallel reduction(max : response_bytes) if (batch_work >= kParallelWork)
      {
        std::vector<float> responses(chunk);  // per thread: one candidate's responses on one block
        std::vector<std::uint32_t> bin_of(chunk);  // and their bins
        [[maybe_unused]] detail::BlockOf<C> block;
        response_bytes = responses.size() * sizeof(float) + bin_of.size() * sizeof(std::uint32_t);
#pragma omp for schedule(dynamic)
        for (std::size_t j = 0; j < jobs.size(); ++j) {
          const detail::Job& job = jobs[j];
          const std::size_t si = job.pair;
          const auto& cands = candidates[si];
          const std::uint32_t* offsets = bin_offset[si].data();
          const std::uint32_t k0 = job.begin, k1 = job.end;
          Stats* b = bins.data() + job.bins_offset;
          for (std::uint32_t q = offsets[k0]; q < offsets[k1]; ++q) b[q].clear();
          const std::uint32_t* pts = score_ptr[si];
          const std::uint32_t m = score_n[si];
          float* resp = responses.data();
          for (std::uint32_t c0 = 0; c0 < m; c0 += chunk) {
            const std::uint32_t len = std::min(chunk, m - c0);
            if constexpr (BlockResponses<C>) ctx.load_block(pts + c0, len, block);
            for (std::uint32_t k = k0; k < k1; ++k) {
              if constexpr (BlockResponses<C>)
                ctx.responses(cands[k].feature, block, resp);
              else
                for (std::uint32_t i = 0; i < len; ++i) resp[i] = ctx.response(cands[k].feature, pts[c0 + i]);
              threshold_bins(resp, len, cands[k].thresholds.data(), cands[k].thresholds.size(), bin_of.data());
              Stats* kbins = b + offsets[k];
              for (std::uint32_t i = 0; i < len; ++i) ctx.accumulate(kbins[bin_of[i]], pts[c0 + i]);
            }
          }
        }
        if constexpr (requires { block.memory_bytes(); }) response_bytes += block.memory_bytes();
      }
      out.peak_working_bytes =
          std::max(out.peak_working_bytes, bins.size() * sizeof(Stats) + subsample.size() * sizeof(std::uint32_t) +
                                               static_cast<std::size_t>(omp_get_max_threads()) * response_bytes);

      // Threshold sweep per pair: left grows bin by bin; right is the parent minus left when the
      // statistics can subtract exactly (integer counts), else a suffix merge.
      constexpr bool kSubtract = requires(Stats a, const Stats& o) { a.subtract(o); };
      const std::size_t pairs = (node_end - node_begin) * static_cast<std::size_t>(K);
      std::vector<detail::BestSplit> pair_best(pairs);
#pragma omp parallel if (pairs * static_cast<std::size_t>(T) >= kParallelWork / 16)
      {
        std::vector<Stats> suffix;  // per thread, reused across pairs
#pragma omp for schedule(dynamic, 16)
        for (std::size_t p = 0; p < pairs; ++p) {
          const std::size_t si = node_begin + p / K;
          const int k = static_cast<int>(p % K);
          const Stats& parent = score_stats[si];
          const auto& cand = candidates[si][k];
          const std::size_t nb = cand.thresholds.size() + 1;
          const Stats* bin = bins.data() + node_base[si - node_begin] + bin_offset[si][k];
          if constexpr (!kSubtract) {
            suffix.assign(nb, ctx.empty_statistics());
            for (std::size_t q = nb - 1; q-- > 0;) {
              suffix[q] = suffix[q + 1];
              suffix[q].merge(bin[q + 1]);
            }
          }
          Stats left = ctx.empty_statistics(), right = parent;
          detail::BestSplit& pb = pair_best[p];
          for (std::size_t q = 0; q + 1 < nb; ++q) {
            left.merge(bin[q]);
            if constexpr (kSubtract) right.subtract(bin[q]);
            if (q > 0 && bin[q].sample_count() == 0) continue;  // the same partition as threshold q-1
            const Stats* r = &right;
            if constexpr (!kSubtract) r = &suffix[q];
            const std::uint64_t nl = left.sample_count(), nr = r->sample_count();
            if (nl == 0 || nr == 0) continue;
            const double g = ctx.gain(parent, left, *r);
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
    // A subsampled node's winner sends an unknown share of all its samples left: count it.
#pragma omp parallel for schedule(dynamic) if (subsample_total > 0)
    for (int si = 0; si < static_cast<int>(splitting.size()); ++si) {
      const Open& n = frontier[splitting[si]];
      detail::BestSplit& b = best[si];
      if (b.candidate < 0 || score_n[si] == n.end - n.begin) continue;
      const Feature& f = candidates[si][b.candidate].feature;
      std::uint64_t left = 0;
      for (std::uint32_t k = n.begin; k < n.end; ++k) left += ctx.response(f, samples[k]) < b.threshold;
      b.left = left;
      b.right = (n.end - n.begin) - left;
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
#pragma omp parallel for schedule(dynamic) if (level.samples >= kParallelWork)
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
#pragma omp parallel for schedule(dynamic) if (level.samples >= kParallelWork)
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
