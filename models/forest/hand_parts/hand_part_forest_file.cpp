#include "models/forest/hand_parts/hand_part_forest_file.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/hand_parts.hpp"
#include "models/model_file.hpp"

#include <cmath>
#include <cstdio>
#include <fmt/format.h>

namespace hf::forest {

namespace {
std::vector<hsize_t> chunk_of(hsize_t n, hsize_t row = 1) {
  if (n == 0) return {};
  return row == 1 ? std::vector<hsize_t>{std::min<hsize_t>(n, 65536)} : std::vector<hsize_t>{std::min<hsize_t>(n, 16384), row};
}

template <typename T>
void write_column(H5::Group& g, const std::string& name, const std::vector<T>& v, hsize_t row = 1) {
  std::vector<hsize_t> dims = {v.size() / row};
  if (row > 1) dims.push_back(row);
  core::h5::write_dataset(g, name, dims, v.data(), chunk_of(v.size() / row, row));
}

template <typename T>
std::vector<T> read_column(const H5::Group& g, const std::string& name, std::size_t expected, const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<T> v = core::h5::read_dataset<T>(g, name, &dims, where);
  if (v.size() != expected)
    throw core::Error(fmt::format("{}: dataset '{}' holds {} values where {} were expected", where, name, v.size(), expected));
  return v;
}
}  // namespace

nlohmann::json training_metrics_json(const HandPartForest& forest) {
  nlohmann::json m = nlohmann::json::array();
  for (std::size_t t = 0; t < forest.levels.size(); ++t)
    for (const LevelMetrics& l : forest.levels[t])
      m.push_back({{"tree", t}, {"depth", l.depth}, {"nodes", l.nodes}, {"splits", l.splits}, {"leaves", l.leaves},
                   {"samples", l.samples}, {"mean_entropy_bits", l.mean_impurity}, {"mean_gain_bits", l.mean_gain}});
  return m;
}

void save_hand_part_forest(const std::filesystem::path& path, const HandPartForest& forest, const char* kind) {
  if (!forest.training_camera)
    throw core::Error(fmt::format("{}: the forest has no training camera (format version {} records one)", path.string(),
                                  kHandPartForestFormatVersion));
  check_training_camera(*forest.training_camera, path.string());
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kind, kHandPartForestFormatVersion, forest.provenance, forest.training_data});
    core::h5::write_attribute(root, "parameters", forest.settings.to_json().dump());
    core::h5::write_attribute(root, "feature", std::string("depth_difference"));
    nlohmann::json names = nlohmann::json::array();
    for (int c = 0; c < forest.class_count(); ++c) names.push_back(std::string(datasets::part_name(static_cast<std::uint8_t>(c))));
    core::h5::write_attribute(root, "class_names", names.dump());
    core::h5::write_attribute(root, "training_metrics", training_metrics_json(forest).dump());
    core::h5::write_attribute(root, "tree_count", static_cast<std::int64_t>(forest.trees.size()));

    H5::Group trees = core::h5::create_ordered_group(root, "trees");
    for (std::size_t t = 0; t < forest.trees.size(); ++t) {
      const auto& tree = forest.trees[t];
      H5::Group g = trees.createGroup(std::to_string(t));
      core::h5::write_attribute(g, "root", static_cast<std::int64_t>(tree.root));
      core::h5::write_attribute(g, "leaf_offset", static_cast<std::int64_t>(forest.leaf_offset[t]));
      core::h5::write_attribute(g, "leaf_count", static_cast<std::int64_t>(tree.leaf_count));
      // The node records as the schema's columns.
      const std::size_t S = tree.split_count();
      std::vector<std::int32_t> left(S), right(S);
      std::vector<float> threshold(S), offsets(4 * S);
      for (std::size_t i = 0; i < S; ++i) {
        const auto& n = tree.nodes[i];
        left[i] = n.child[0], right[i] = n.child[1], threshold[i] = n.threshold;
        const DepthDifferenceFeature& f = n.feature;
        offsets[4 * i] = f.u_dx_px_m, offsets[4 * i + 1] = f.u_dy_px_m;
        offsets[4 * i + 2] = f.v_dx_px_m, offsets[4 * i + 3] = f.v_dy_px_m;
      }
      write_column(g, "kind", tree.kind);
      write_column(g, "left", left);
      write_column(g, "right", right);
      write_column(g, "threshold_mm", threshold);
      write_column(g, "offsets_px_m", offsets, 4);
    }
    write_column(root, "leaf_posterior", forest.dense_leaf_posterior(), static_cast<hsize_t>(forest.class_count()));
    H5::Group jr = root.createGroup("joint_regressor");
    const auto& r = forest.joints;
    write_column(jr, "part_a", std::vector<std::int32_t>(r.part_a.begin(), r.part_a.end()));
    write_column(jr, "part_b", std::vector<std::int32_t>(r.part_b.begin(), r.part_b.end()));
    write_column(jr, "t", std::vector<double>(r.t.begin(), r.t.end()));
    write_column(jr, "zeta_mm", std::vector<double>(r.zeta_mm.begin(), r.zeta_mm.end()));
    core::h5::write_attribute(jr, "fitted_frames", static_cast<std::int64_t>(r.fitted_frames));
    datasets::h5::write_training_camera(root, *forest.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write model ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

HandPartForest load_hand_part_forest(const std::filesystem::path& path, const char* kind) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  HandPartForest forest;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kind, {1, kHandPartForestFormatVersion});
    forest.provenance = header.provenance;
    forest.training_data = header.training_data;
    try {
      forest.settings = RdfSettings::from_json(nlohmann::json::parse(core::h5::read_string_attribute(root, "parameters", where)),
                                               where + ": attribute 'parameters'");
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'parameters' is not JSON ({})", where, e.what()));
    }
    if (core::h5::read_string_attribute(root, "feature", where) != "depth_difference")
      throw core::Error(fmt::format("{}: attribute 'feature' is not 'depth_difference'", where));
    const int C = forest.class_count();
    const std::int64_t tree_count = core::h5::read_int_attribute(root, "tree_count", where);
    if (tree_count < 1 || tree_count > 100000) throw core::Error(fmt::format("{}: attribute 'tree_count' is {}", where, tree_count));
    std::vector<hsize_t> dims;
    forest.leaf_posterior = core::h5::read_dataset<float>(root, "leaf_posterior", &dims, where);
    if (dims.size() != 2 || dims[1] != static_cast<hsize_t>(C))
      throw core::Error(fmt::format("{}: dataset 'leaf_posterior' must be [leaves, {}]", where, C));
    for (float p : forest.leaf_posterior)
      if (!std::isfinite(p) || p < 0 || p > 1.0001f) throw core::Error(fmt::format("{}: dataset 'leaf_posterior' holds {}", where, p));
    const std::int64_t total_leaves = static_cast<std::int64_t>(dims[0]);
    if (!root.nameExists("trees")) throw core::Error(fmt::format("{}: missing group 'trees'", where));
    H5::Group trees = root.openGroup("trees");
    for (std::int64_t t = 0; t < tree_count; ++t) {
      const std::string name = std::to_string(t), tw = fmt::format("{}: tree {}", where, t);
      if (!trees.nameExists(name)) throw core::Error(fmt::format("{}: missing group 'trees/{}'", where, name));
      H5::Group g = trees.openGroup(name);
      TreeTable<DepthDifferenceFeature> tree;
      tree.root = static_cast<NodeRef>(core::h5::read_int_attribute(g, "root", tw));
      const std::int64_t offset = core::h5::read_int_attribute(g, "leaf_offset", tw);
      tree.leaf_count = static_cast<std::int32_t>(core::h5::read_int_attribute(g, "leaf_count", tw));
      if (offset < 0 || tree.leaf_count < 1 || offset + tree.leaf_count > total_leaves)
        throw core::Error(fmt::format("{}: leaves [{}, {}) outside the {} rows of 'leaf_posterior'", tw, offset,
                                offset + tree.leaf_count, total_leaves));
      std::vector<hsize_t> kd;
      tree.kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &kd, tw);
      const std::size_t S = tree.kind.size();
      {  // the schema's columns, gathered into the node records (the columns are freed here)
        const auto left = read_column<std::int32_t>(g, "left", S, tw), right = read_column<std::int32_t>(g, "right", S, tw);
        const auto threshold = read_column<float>(g, "threshold_mm", S, tw);
        const auto off = read_column<float>(g, "offsets_px_m", 4 * S, tw);
        // A NaN offset or threshold would send every pixel down one branch without a word.
        for (std::size_t i = 0; i < S; ++i)
          if (!std::isfinite(threshold[i])) throw core::Error(fmt::format("{}: 'threshold_mm' of node {} is {}", tw, i, threshold[i]));
        for (std::size_t k = 0; k < 4 * S; ++k)
          if (!std::isfinite(off[k]) || std::fabs(off[k]) > 1e6f)
            throw core::Error(fmt::format("{}: 'offsets_px_m' of node {} is {}", tw, k / 4, off[k]));
        tree.nodes.resize(S);
        for (std::size_t i = 0; i < S; ++i)
          tree.nodes[i] = {{off[4 * i], off[4 * i + 1], off[4 * i + 2], off[4 * i + 3]}, threshold[i], {left[i], right[i]}};
      }
      // Children must point forward (breadth-first order), so traversal always terminates.
      auto check_ref = [&](NodeRef r, std::int64_t from, const char* field) {
        if (is_leaf(r) ? leaf_of_ref(r) >= tree.leaf_count : (r >= static_cast<NodeRef>(S) || r <= from))
          throw core::Error(fmt::format("{}: '{}' of node {} is {}, out of range", tw, field, from, r));
      };
      check_ref(tree.root, -1, "root");
      for (std::size_t i = 0; i < S; ++i) {
        if (tree.kind[i] != static_cast<std::uint8_t>(NodeKind::kBinaryTest))
          throw core::Error(fmt::format("{}: node {} has unknown kind {}", tw, i, tree.kind[i]));
        check_ref(tree.nodes[i].child[0], static_cast<std::int64_t>(i), "left");
        check_ref(tree.nodes[i].child[1], static_cast<std::int64_t>(i), "right");
      }
      forest.leaf_offset.push_back(static_cast<std::int32_t>(offset));
      forest.trees.push_back(std::move(tree));
    }
    if (!root.nameExists("joint_regressor")) throw core::Error(fmt::format("{}: missing group 'joint_regressor'", where));
    H5::Group jr = root.openGroup("joint_regressor");
    const std::string jw = where + ": joint_regressor";
    const auto a = read_column<std::int32_t>(jr, "part_a", 21, jw), b = read_column<std::int32_t>(jr, "part_b", 21, jw);
    const auto tt = read_column<double>(jr, "t", 21, jw), z = read_column<double>(jr, "zeta_mm", 21, jw);
    for (int j = 0; j < 21; ++j) {
      if (a[j] < 0 || a[j] >= datasets::kLabelledPartCount || b[j] < 0 || b[j] >= datasets::kLabelledPartCount)
        throw core::Error(fmt::format("{}: joint {} refers to part {} / {}", jw, j, a[j], b[j]));
      if (!std::isfinite(tt[j]) || !std::isfinite(z[j]) || std::fabs(z[j]) > 1000)
        throw core::Error(fmt::format("{}: joint {} has t {} and zeta_mm {} (finite, |zeta| <= 1000 mm)", jw, j, tt[j], z[j]));
      forest.joints.part_a[j] = a[j], forest.joints.part_b[j] = b[j], forest.joints.t[j] = tt[j], forest.joints.zeta_mm[j] = z[j];
    }
    forest.joints.fitted_frames = static_cast<std::uint64_t>(core::h5::read_int_attribute(jr, "fitted_frames", jw));
    const nlohmann::json metrics = nlohmann::json::parse(core::h5::read_string_attribute(root, "training_metrics", where));
    forest.levels.assign(forest.trees.size(), {});
    for (const auto& m : metrics) {
      const std::size_t t = m.at("tree");
      if (t >= forest.levels.size()) throw core::Error(fmt::format("{}: training_metrics names tree {}", where, t));
      forest.levels[t].push_back({m.at("depth"), m.at("nodes"), m.at("splits"), m.at("leaves"), m.at("samples"),
                                  m.at("mean_entropy_bits"), m.at("mean_gain_bits")});
    }
    if (header.format_version >= 2) {
      forest.training_camera = datasets::h5::read_training_camera(root, where);
      check_training_camera(*forest.training_camera, where);
    } else {
      fmt::print(stderr, "warning: {} has no training camera (format version 1); probes are not rescaled\n", where);
    }
    forest.prepare_inference();
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read model ({})", where, e.getDetailMsg()));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: malformed JSON attribute ({})", where, e.what()));
  }
  return forest;
}

}  // namespace hf::forest
