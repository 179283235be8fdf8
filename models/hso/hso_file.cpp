#include "models/hso/hso_file.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::hso {

namespace {
constexpr const char* kFeature = "centred_depth_difference";
constexpr float kMaxOffsetMm = 5000;

template <typename T>
void write_column(H5::Group& g, const std::string& name, const std::vector<T>& v, hsize_t row = 1) {
  std::vector<hsize_t> dims = {v.size() / row};
  if (row > 1) dims.push_back(row);
  std::vector<hsize_t> chunk;
  if (!v.empty()) chunk = row == 1 ? std::vector<hsize_t>{std::min<hsize_t>(dims[0], 65536)} : std::vector<hsize_t>{std::min<hsize_t>(dims[0], 4096), row};
  core::h5::write_dataset(g, name, dims, v.data(), chunk);
}

template <typename T>
std::vector<T> read_column(const H5::Group& g, const std::string& name, std::size_t expected, std::size_t row, const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<T> v = core::h5::read_dataset<T>(g, name, &dims, where);
  if (v.size() != expected * row || (row > 1 && (dims.size() != 2 || dims[1] != row)))
    throw core::Error(fmt::format("{}: dataset '{}' holds {} values where {} rows of {} were expected", where, name, v.size(), expected, row));
  return v;
}

void check_values(const std::vector<float>& v, const char* name, float lo, float hi, const std::string& where) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]) || v[k] < lo || v[k] > hi)
      throw core::Error(fmt::format("{}: dataset '{}' holds {} at {} (finite, in [{}, {}])", where, name, v[k], k, lo, hi));
}

void write_tree(H5::Group& g, const forest::TreeTable<forest::DepthDifferenceFeature>& tree, std::int32_t leaf_offset) {
  core::h5::write_attribute(g, "root", static_cast<std::int64_t>(tree.root));
  core::h5::write_attribute(g, "leaf_offset", static_cast<std::int64_t>(leaf_offset));
  core::h5::write_attribute(g, "leaf_count", static_cast<std::int64_t>(tree.leaf_count));
  const std::size_t S = tree.split_count();
  std::vector<std::int32_t> left(S), right(S);
  std::vector<float> threshold(S), offsets(4 * S);
  for (std::size_t i = 0; i < S; ++i) {
    const auto& n = tree.nodes[i];
    left[i] = n.child[0], right[i] = n.child[1], threshold[i] = n.threshold;
    offsets[4 * i] = n.feature.u_dx_px_m, offsets[4 * i + 1] = n.feature.u_dy_px_m;
    offsets[4 * i + 2] = n.feature.v_dx_px_m, offsets[4 * i + 3] = n.feature.v_dy_px_m;
  }
  write_column(g, "kind", tree.kind);
  write_column(g, "left", left);
  write_column(g, "right", right);
  write_column(g, "threshold_mm", threshold);
  write_column(g, "offsets_px_m", offsets, 4);
}

forest::TreeTable<forest::DepthDifferenceFeature> read_tree(const H5::Group& g, std::int64_t expected_offset, const std::string& tw) {
  forest::TreeTable<forest::DepthDifferenceFeature> tree;
  tree.root = static_cast<forest::NodeRef>(core::h5::read_int_attribute(g, "root", tw));
  const std::int64_t offset = core::h5::read_int_attribute(g, "leaf_offset", tw);
  const std::int64_t count = core::h5::read_int_attribute(g, "leaf_count", tw);
  if (offset != expected_offset || count < 1 || count > (std::int64_t{1} << 30))
    throw core::Error(fmt::format("{}: leaves [{}, {}) do not follow the previous tree's (offset {})", tw, offset, offset + count, expected_offset));
  tree.leaf_count = static_cast<std::int32_t>(count);
  std::vector<hsize_t> kd;
  tree.kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &kd, tw);
  const std::size_t S = tree.kind.size();
  const auto left = read_column<std::int32_t>(g, "left", S, 1, tw), right = read_column<std::int32_t>(g, "right", S, 1, tw);
  const auto threshold = read_column<float>(g, "threshold_mm", S, 1, tw);
  const auto off = read_column<float>(g, "offsets_px_m", S, 4, tw);
  check_values(threshold, "threshold_mm", -1e6f, 1e6f, tw);
  check_values(off, "offsets_px_m", -1e6f, 1e6f, tw);
  tree.nodes.resize(S);
  for (std::size_t i = 0; i < S; ++i) tree.nodes[i] = {{off[4 * i], off[4 * i + 1], off[4 * i + 2], off[4 * i + 3]}, threshold[i], {left[i], right[i]}};
  // Children point forward (breadth-first order), so every walk ends.
  auto check_ref = [&](forest::NodeRef r, std::int64_t from, const char* field) {
    if (forest::is_leaf(r) ? forest::leaf_of_ref(r) >= tree.leaf_count : (r >= static_cast<forest::NodeRef>(S) || r <= from))
      throw core::Error(fmt::format("{}: '{}' of node {} is {}, out of range", tw, field, from, r));
  };
  check_ref(tree.root, -1, "root");
  for (std::size_t i = 0; i < S; ++i) {
    if (tree.kind[i] != static_cast<std::uint8_t>(forest::NodeKind::kBinaryTest))
      throw core::Error(fmt::format("{}: node {} has unknown kind {}", tw, i, tree.kind[i]));
    check_ref(tree.nodes[i].child[0], static_cast<std::int64_t>(i), "left");
    check_ref(tree.nodes[i].child[1], static_cast<std::int64_t>(i), "right");
  }
  return tree;
}

nlohmann::json metrics_json(const PartialPoseForest& f) {
  nlohmann::json m = nlohmann::json::array();
  for (std::size_t t = 0; t < f.levels.size(); ++t)
    for (const forest::LevelMetrics& l : f.levels[t])
      m.push_back({{"tree", t}, {"depth", l.depth}, {"nodes", l.nodes}, {"splits", l.splits}, {"leaves", l.leaves}, {"samples", l.samples},
                   {"mean_trace_mm2", l.mean_impurity}, {"mean_gain_mm2", l.mean_gain}});
  return m;
}

PartialPoseForest read_forest(const H5::Group& g, int p, const std::string& pw) {
  PartialPoseForest f;
  f.zeta_dims = static_cast<int>(core::h5::read_int_attribute(g, "zeta_dims", pw));
  f.theta_dims = static_cast<int>(core::h5::read_int_attribute(g, "theta_dims", pw));
  if (f.zeta_dims != partial_poses()[p].zeta_dims() || f.theta_dims != partial_poses()[p].theta_dims)
    throw core::Error(fmt::format("{}: dimensions {} x {} are not partial pose {}'s ({} x {})", pw, f.zeta_dims, f.theta_dims, p,
                                  partial_poses()[p].zeta_dims(), partial_poses()[p].theta_dims));
  const std::int64_t tree_count = core::h5::read_int_attribute(g, "tree_count", pw);
  if (tree_count < range::kTrees.lo || tree_count > range::kTrees.hi) throw core::Error(fmt::format("{}: attribute 'tree_count' is {}", pw, tree_count));
  if (!g.nameExists("trees")) throw core::Error(fmt::format("{}: missing group 'trees'", pw));
  H5::Group trees = g.openGroup("trees");
  std::int64_t leaves = 0;
  for (std::int64_t t = 0; t < tree_count; ++t) {
    const std::string name = std::to_string(t);
    if (!trees.nameExists(name)) throw core::Error(fmt::format("{}: missing group 'trees/{}'", pw, name));
    f.trees.push_back(read_tree(trees.openGroup(name), leaves, fmt::format("{}: tree {}", pw, t)));
    f.leaf_offset.push_back(static_cast<std::int32_t>(leaves));
    leaves += f.trees.back().leaf_count;
  }
  std::vector<hsize_t> dims;
  f.leaf_first_cluster = core::h5::read_dataset<std::int32_t>(g, "leaf_first_cluster", &dims, pw);
  if (static_cast<std::int64_t>(f.leaf_first_cluster.size()) != leaves + 1 || f.leaf_first_cluster.front() != 0)
    throw core::Error(fmt::format("{}: 'leaf_first_cluster' must hold {} values from 0", pw, leaves + 1));
  for (std::size_t l = 0; l + 1 < f.leaf_first_cluster.size(); ++l)
    if (f.leaf_first_cluster[l + 1] <= f.leaf_first_cluster[l])
      throw core::Error(fmt::format("{}: 'leaf_first_cluster' does not rise at leaf {} (every leaf has a cluster)", pw, l));
  const auto C = static_cast<std::size_t>(f.leaf_first_cluster.back());
  f.cluster_weight = read_column<float>(g, "cluster_weight", C, 1, pw);
  f.cluster_zeta_mm = read_column<float>(g, "cluster_zeta_mm", C, static_cast<std::size_t>(f.zeta_dims), pw);
  f.cluster_theta_mean = read_column<float>(g, "cluster_theta_mean", C, static_cast<std::size_t>(f.theta_dims), pw);
  f.cluster_theta_std = read_column<float>(g, "cluster_theta_std", C, static_cast<std::size_t>(f.theta_dims), pw);
  check_values(f.cluster_weight, "cluster_weight", 1e-9f, 1.0f, pw);
  check_values(f.cluster_zeta_mm, "cluster_zeta_mm", -kMaxOffsetMm, kMaxOffsetMm, pw);
  check_values(f.cluster_theta_mean, "cluster_theta_mean", -kMaxOffsetMm, kMaxOffsetMm, pw);
  check_values(f.cluster_theta_std, "cluster_theta_std", 0.f, kMaxOffsetMm, pw);
  for (std::size_t l = 0; l < f.leaf_count(); ++l) {
    double sum = 0;
    for (std::int32_t c = f.leaf_first_cluster[l]; c < f.leaf_first_cluster[l + 1]; ++c) sum += f.cluster_weight[c];
    if (std::fabs(sum - 1.0) > 1e-3) throw core::Error(fmt::format("{}: the cluster weights of leaf {} sum to {}, not 1", pw, l, sum));
  }
  const nlohmann::json metrics = nlohmann::json::parse(core::h5::read_string_attribute(g, "training_metrics", pw));
  f.levels.assign(f.trees.size(), {});
  for (const auto& m : metrics) {
    const std::size_t t = m.at("tree");
    if (t >= f.levels.size()) throw core::Error(fmt::format("{}: training_metrics names tree {}", pw, t));
    f.levels[t].push_back({m.at("depth"), m.at("nodes"), m.at("splits"), m.at("leaves"), m.at("samples"), m.at("mean_trace_mm2"), m.at("mean_gain_mm2")});
  }
  return f;
}
}  // namespace

void save_hso_model(const std::filesystem::path& path, const HsoModel& m) {
  forest::check_training_camera(m.training_camera, path.string());
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kHsoModelKind, kHsoFormatVersion, m.provenance, m.training_data});
    core::h5::write_attribute(root, "parameters", m.settings.to_json().dump());
    core::h5::write_attribute(root, "feature", std::string(kFeature));
    core::h5::write_attribute(root, "rig", std::string(kHsoRig));
    core::h5::write_attribute(root, "partial_pose_count", static_cast<std::int64_t>(kPartialPoseCount));
    H5::Group partial = core::h5::create_ordered_group(root, "partial_poses");
    for (int p = 0; p < kPartialPoseCount; ++p) {
      const PartialPoseForest& f = m.forests[p];
      if (f.trees.empty() || f.leaf_offset.size() != f.trees.size() || f.zeta_dims != partial_poses()[p].zeta_dims() ||
          f.cluster_zeta_mm.size() != f.cluster_count() * f.zeta_dims || f.cluster_theta_mean.size() != f.cluster_count() * f.theta_dims)
        throw core::Error(fmt::format("{}: the tables of partial pose {} do not fit together", path.string(), p));
      H5::Group g = partial.createGroup(std::to_string(p));
      core::h5::write_attribute(g, "zeta_dims", static_cast<std::int64_t>(f.zeta_dims));
      core::h5::write_attribute(g, "theta_dims", static_cast<std::int64_t>(f.theta_dims));
      core::h5::write_attribute(g, "tree_count", static_cast<std::int64_t>(f.trees.size()));
      core::h5::write_attribute(g, "training_metrics", metrics_json(f).dump());
      H5::Group trees = core::h5::create_ordered_group(g, "trees");
      for (std::size_t t = 0; t < f.trees.size(); ++t) {
        H5::Group tg = trees.createGroup(std::to_string(t));
        write_tree(tg, f.trees[t], f.leaf_offset[t]);
      }
      write_column(g, "leaf_first_cluster", f.leaf_first_cluster);
      write_column(g, "cluster_weight", f.cluster_weight);
      write_column(g, "cluster_zeta_mm", f.cluster_zeta_mm, static_cast<hsize_t>(f.zeta_dims));
      write_column(g, "cluster_theta_mean", f.cluster_theta_mean, static_cast<hsize_t>(f.theta_dims));
      write_column(g, "cluster_theta_std", f.cluster_theta_std, static_cast<hsize_t>(f.theta_dims));
    }
    datasets::h5::write_training_camera(root, m.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write model ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

HsoModel load_hso_model(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  HsoModel m;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kHsoModelKind, {kHsoFormatVersion});
    m.provenance = header.provenance;
    m.training_data = header.training_data;
    try {
      m.settings = HsoSettings::from_json(nlohmann::json::parse(core::h5::read_string_attribute(root, "parameters", where)),
                                          where + ": attribute 'parameters'");
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'parameters' is not JSON ({})", where, e.what()));
    }
    if (core::h5::read_string_attribute(root, "feature", where) != kFeature)
      throw core::Error(fmt::format("{}: attribute 'feature' is not '{}'", where, kFeature));
    if (core::h5::read_string_attribute(root, "rig", where) != kHsoRig)
      throw core::Error(fmt::format("{}: attribute 'rig' is not '{}'", where, kHsoRig));
    if (core::h5::read_int_attribute(root, "partial_pose_count", where) != kPartialPoseCount)
      throw core::Error(fmt::format("{}: attribute 'partial_pose_count' is not {}", where, kPartialPoseCount));
    if (!root.nameExists("partial_poses")) throw core::Error(fmt::format("{}: missing group 'partial_poses'", where));
    H5::Group partial = root.openGroup("partial_poses");
    for (int p = 0; p < kPartialPoseCount; ++p) {
      const std::string name = std::to_string(p);
      if (!partial.nameExists(name)) throw core::Error(fmt::format("{}: missing group 'partial_poses/{}'", where, name));
      m.forests[p] = read_forest(partial.openGroup(name), p, fmt::format("{}: partial pose {}", where, p));
    }
    m.training_camera = datasets::h5::read_training_camera(root, where);
    forest::check_training_camera(m.training_camera, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read model ({})", where, e.getDetailMsg()));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: malformed JSON attribute ({})", where, e.what()));
  }
  return m;
}

}  // namespace hf::hso
