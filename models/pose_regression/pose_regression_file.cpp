#include "models/pose_regression/pose_regression_file.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"
#include "models/pose_regression/joint_count_dispatch.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::pose_regression {

namespace {
constexpr const char* kFeature = "centred_depth_difference";
constexpr float kMaxOffsetMm = 5000;  // no joint lies 5 m from its reference point

template <typename T>
void write_column(H5::Group& g, const std::string& name, const std::vector<T>& v, hsize_t row = 1) {
  std::vector<hsize_t> dims = {v.size() / row};
  if (row > 1) dims.push_back(row);
  std::vector<hsize_t> chunk;
  if (!v.empty()) chunk = row == 1 ? std::vector<hsize_t>{std::min<hsize_t>(dims[0], 65536)} : std::vector<hsize_t>{std::min<hsize_t>(dims[0], 4096), row};
  core::h5::write_dataset(g, name, dims, v.data(), chunk);
}

template <typename T>
std::vector<T> read_column(const H5::Group& g, const std::string& name, std::size_t expected, const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<T> v = core::h5::read_dataset<T>(g, name, &dims, where);
  if (v.size() != expected)
    throw core::Error(fmt::format("{}: dataset '{}' holds {} values where {} were expected", where, name, v.size(), expected));
  return v;
}

std::vector<float> read_leaf_table(const H5::Group& root, const char* name, std::size_t width, bool non_negative,
                                   const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<float> v = core::h5::read_dataset<float>(root, name, &dims, where);
  if (dims.size() != 2 || dims[1] != width || dims[0] < 1)
    throw core::Error(fmt::format("{}: dataset '{}' must be [leaves >= 1, {}]", where, name, width));
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]) || std::fabs(v[k]) > kMaxOffsetMm || (non_negative && v[k] < 0))
      throw core::Error(fmt::format("{}: dataset '{}' holds {} at leaf {}, dimension {} (finite, |value| <= {} mm{})", where,
                                    name, v[k], k / width, k % width, kMaxOffsetMm, non_negative ? ", >= 0" : ""));
  return v;
}

forest::TreeTable<forest::DepthDifferenceFeature> read_tree(const H5::Group& g, std::int64_t total_leaves, const std::string& tw,
                                                            std::int32_t& leaf_offset) {
  forest::TreeTable<forest::DepthDifferenceFeature> tree;
  tree.root = static_cast<forest::NodeRef>(core::h5::read_int_attribute(g, "root", tw));
  const std::int64_t offset = core::h5::read_int_attribute(g, "leaf_offset", tw);
  const std::int64_t count = core::h5::read_int_attribute(g, "leaf_count", tw);
  if (offset < 0 || count < 1 || offset + count > total_leaves)
    throw core::Error(fmt::format("{}: leaves [{}, {}) outside the {} leaf rows", tw, offset, offset + count, total_leaves));
  tree.leaf_count = static_cast<std::int32_t>(count);
  leaf_offset = static_cast<std::int32_t>(offset);
  std::vector<hsize_t> kd;
  tree.kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &kd, tw);
  const std::size_t S = tree.kind.size();
  const auto left = read_column<std::int32_t>(g, "left", S, tw), right = read_column<std::int32_t>(g, "right", S, tw);
  const auto threshold = read_column<float>(g, "threshold_mm", S, tw);
  const auto off = read_column<float>(g, "offsets_px_m", 4 * S, tw);
  for (std::size_t i = 0; i < S; ++i)
    if (!std::isfinite(threshold[i])) throw core::Error(fmt::format("{}: 'threshold_mm' of node {} is {}", tw, i, threshold[i]));
  for (std::size_t k = 0; k < 4 * S; ++k)
    if (!std::isfinite(off[k]) || std::fabs(off[k]) > 1e6f)
      throw core::Error(fmt::format("{}: 'offsets_px_m' of node {} is {}", tw, k / 4, off[k]));
  tree.nodes.resize(S);
  for (std::size_t i = 0; i < S; ++i)
    tree.nodes[i] = {{off[4 * i], off[4 * i + 1], off[4 * i + 2], off[4 * i + 3]}, threshold[i], {left[i], right[i]}};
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
}  // namespace

nlohmann::json training_metrics_json(const PoseRegressionForest& forest) {
  nlohmann::json m = nlohmann::json::array();
  for (std::size_t t = 0; t < forest.levels.size(); ++t)
    for (const forest::LevelMetrics& l : forest.levels[t])
      m.push_back({{"tree", t}, {"depth", l.depth}, {"nodes", l.nodes}, {"splits", l.splits}, {"leaves", l.leaves},
                   {"samples", l.samples}, {"mean_trace_mm2", l.mean_impurity}, {"mean_gain_mm2", l.mean_gain}});
  return m;
}

void save_pose_regression_forest(const std::filesystem::path& path, const PoseRegressionForest& f) {
  forest::check_training_camera(f.training_camera, path.string());
  if (f.trees.empty() || f.leaf_offset.size() != f.trees.size() || f.leaf_mean_mm.size() != f.leaf_spread_mm.size() ||
      f.leaf_count() * f.dimensions() != f.leaf_mean_mm.size())
    throw core::Error(fmt::format("{}: the forest's tables do not fit together", path.string()));
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {model_kind(f.kind()), kPoseRegressionFormatVersion, f.provenance, f.training_data});
    core::h5::write_attribute(root, "parameters", f.settings.to_json().dump());
    core::h5::write_attribute(root, "feature", std::string(kFeature));
    core::h5::write_attribute(root, "joint_layout", f.joint_layout);
    core::h5::write_attribute(root, "joint_count", static_cast<std::int64_t>(f.joint_count));
    core::h5::write_attribute(root, "training_metrics", training_metrics_json(f).dump());
    core::h5::write_attribute(root, "tree_count", static_cast<std::int64_t>(f.trees.size()));
    H5::Group trees = core::h5::create_ordered_group(root, "trees");
    for (std::size_t t = 0; t < f.trees.size(); ++t) {
      const auto& tree = f.trees[t];
      H5::Group g = trees.createGroup(std::to_string(t));
      core::h5::write_attribute(g, "root", static_cast<std::int64_t>(tree.root));
      core::h5::write_attribute(g, "leaf_offset", static_cast<std::int64_t>(f.leaf_offset[t]));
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
    write_column(root, "leaf_mean_mm", f.leaf_mean_mm, f.dimensions());
    write_column(root, "leaf_spread_mm", f.leaf_spread_mm, f.dimensions());
    datasets::h5::write_training_camera(root, f.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write model ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

PoseRegressionForest load_pose_regression_forest(const std::filesystem::path& path, PoseRegressionKind expected) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  PoseRegressionForest f;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, model_kind(expected), {kPoseRegressionFormatVersion});
    f.provenance = header.provenance;
    f.training_data = header.training_data;
    try {
      f.settings = PoseRegressionSettings::from_json(nlohmann::json::parse(core::h5::read_string_attribute(root, "parameters", where)),
                                                     expected, where + ": attribute 'parameters'");
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'parameters' is not JSON ({})", where, e.what()));
    }
    if (core::h5::read_string_attribute(root, "feature", where) != kFeature)
      throw core::Error(fmt::format("{}: attribute 'feature' is not '{}'", where, kFeature));
    f.joint_layout = core::h5::read_string_attribute(root, "joint_layout", where);
    const std::int64_t J = core::h5::read_int_attribute(root, "joint_count", where);
    const auto names = datasets::benchmark_joint_set_names();
    if (std::find(names.begin(), names.end(), f.joint_layout) == names.end())
      throw core::Error(fmt::format("{}: attribute 'joint_layout' is '{}', not a known joint set", where, f.joint_layout));
    if (J != f.layout().size() || !supported_joint_count(static_cast<int>(J)))
      throw core::Error(fmt::format("{}: attribute 'joint_count' is {}; joint set '{}' has {} (supported: 14, 16, 21)", where, J,
                                    f.joint_layout, f.layout().size()));
    f.joint_count = static_cast<int>(J);
    const std::int64_t tree_count = core::h5::read_int_attribute(root, "tree_count", where);
    if (tree_count < 1 || tree_count > 100000) throw core::Error(fmt::format("{}: attribute 'tree_count' is {}", where, tree_count));
    f.leaf_mean_mm = read_leaf_table(root, "leaf_mean_mm", f.dimensions(), false, where);
    f.leaf_spread_mm = read_leaf_table(root, "leaf_spread_mm", f.dimensions(), true, where);
    if (f.leaf_spread_mm.size() != f.leaf_mean_mm.size())
      throw core::Error(fmt::format("{}: 'leaf_spread_mm' and 'leaf_mean_mm' hold different numbers of leaves", where));
    const auto total_leaves = static_cast<std::int64_t>(f.leaf_count());
    if (!root.nameExists("trees")) throw core::Error(fmt::format("{}: missing group 'trees'", where));
    H5::Group trees = root.openGroup("trees");
    for (std::int64_t t = 0; t < tree_count; ++t) {
      const std::string name = std::to_string(t);
      if (!trees.nameExists(name)) throw core::Error(fmt::format("{}: missing group 'trees/{}'", where, name));
      std::int32_t offset = 0;
      f.trees.push_back(read_tree(trees.openGroup(name), total_leaves, fmt::format("{}: tree {}", where, t), offset));
      f.leaf_offset.push_back(offset);
    }
    const nlohmann::json metrics = nlohmann::json::parse(core::h5::read_string_attribute(root, "training_metrics", where));
    f.levels.assign(f.trees.size(), {});
    for (const auto& m : metrics) {
      const std::size_t t = m.at("tree");
      if (t >= f.levels.size()) throw core::Error(fmt::format("{}: training_metrics names tree {}", where, t));
      f.levels[t].push_back({m.at("depth"), m.at("nodes"), m.at("splits"), m.at("leaves"), m.at("samples"), m.at("mean_trace_mm2"),
                             m.at("mean_gain_mm2")});
    }
    f.training_camera = datasets::h5::read_training_camera(root, where);
    forest::check_training_camera(f.training_camera, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read model ({})", where, e.getDetailMsg()));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: malformed JSON attribute ({})", where, e.what()));
  }
  return f;
}

}  // namespace hf::pose_regression
