#include "models/lrf/lrf_file.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::lrf {

namespace {
constexpr const char* kFeature = "centred_depth_difference";
constexpr float kMaxOffsetMm = 5000;  // no vertex lies 5 m from its parent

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

void write_ltm(H5::Group& g, const latent_tree::LatentTreeModel& ltm) {
  std::vector<std::uint8_t> kind;
  std::vector<std::int32_t> joint, left, right;
  for (const auto& v : ltm.vertices()) {
    kind.push_back(static_cast<std::uint8_t>(v.kind));
    joint.push_back(v.joint), left.push_back(v.children[0]), right.push_back(v.children[1]);
  }
  write_column(g, "kind", kind);
  write_column(g, "joint", joint);
  write_column(g, "left", left);
  write_column(g, "right", right);
}

latent_tree::LatentTreeModel read_ltm(const H5::Group& g, int J, const std::string& w) {
  using namespace latent_tree;
  std::vector<hsize_t> dims;
  const auto kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &dims, w);
  const std::size_t V = kind.size();
  if (V != static_cast<std::size_t>(2 * J - 1)) throw core::Error(fmt::format("{}: {} vertices for {} joints (2 J - 1 expected)", w, V, J));
  const auto joint = read_column<std::int32_t>(g, "joint", V, w), left = read_column<std::int32_t>(g, "left", V, w);
  const auto right = read_column<std::int32_t>(g, "right", V, w);
  RootedTreeSketch sketch;
  for (std::size_t v = 0; v < V; ++v) {
    int label = kLatentLabel;
    if (kind[v] == static_cast<std::uint8_t>(VertexKind::kJoint)) label = joint[v];
    else if (kind[v] == static_cast<std::uint8_t>(VertexKind::kCentroid)) label = kCentroidLabel;
    else if (kind[v] != static_cast<std::uint8_t>(VertexKind::kLatent)) throw core::Error(fmt::format("{}: vertex {} has kind {}", w, v, kind[v]));
    if (label >= J) throw core::Error(fmt::format("{}: vertex {} names joint {} of {}", w, v, label, J));
    std::vector<int> children;
    for (const std::int32_t c : {left[v], right[v]}) {
      if (c < -1 || c >= static_cast<std::int32_t>(V)) throw core::Error(fmt::format("{}: vertex {} has child {}", w, v, c));
      if (c != -1) children.push_back(c);
    }
    sketch.add(label, children);
  }
  LatentTreeModel ltm = make_latent_tree(sketch, J, w);
  for (std::size_t v = 0; v < V; ++v) {
    const LatentTreeVertex& x = ltm.vertex(static_cast<int>(v));
    if (x.children[0] != left[v] || x.children[1] != right[v] || static_cast<std::uint8_t>(x.kind) != kind[v])
      throw core::Error(fmt::format("{}: vertex {} is not in the canonical breadth-first order", w, v));
  }
  return ltm;
}

void write_stage(H5::Group& g, const LrfStage& st) {
  const auto& tree = st.table;
  core::h5::write_attribute(g, "vertex", static_cast<std::int64_t>(st.vertex));
  core::h5::write_attribute(g, "root", static_cast<std::int64_t>(tree.root));
  core::h5::write_attribute(g, "leaf_count", static_cast<std::int64_t>(tree.leaf_count));
  core::h5::write_attribute(g, "error_split_nodes", static_cast<std::int64_t>(st.error_split_nodes));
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
  write_column(g, "division_mm", st.division_mm, kDivisionDimensions);
}

LrfStage read_stage(const H5::Group& g, int expected_vertex, const std::string& w) {
  LrfStage st;
  st.vertex = static_cast<int>(core::h5::read_int_attribute(g, "vertex", w));
  if (st.vertex != expected_vertex)
    throw core::Error(fmt::format("{}: attribute 'vertex' is {}, the LTM's stage vertex is {}", w, st.vertex, expected_vertex));
  auto& tree = st.table;
  tree.root = static_cast<forest::NodeRef>(core::h5::read_int_attribute(g, "root", w));
  const std::int64_t leaves = core::h5::read_int_attribute(g, "leaf_count", w);
  if (leaves < 1 || leaves > (std::int64_t{1} << 30)) throw core::Error(fmt::format("{}: attribute 'leaf_count' is {}", w, leaves));
  tree.leaf_count = static_cast<std::int32_t>(leaves);
  std::vector<hsize_t> kd;
  tree.kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &kd, w);
  const std::size_t S = tree.kind.size();
  const std::int64_t error_nodes = core::h5::read_int_attribute(g, "error_split_nodes", w);
  if (error_nodes < 0 || error_nodes > static_cast<std::int64_t>(S))
    throw core::Error(fmt::format("{}: attribute 'error_split_nodes' is {} of {} split nodes", w, error_nodes, S));
  st.error_split_nodes = static_cast<std::int32_t>(error_nodes);
  const auto left = read_column<std::int32_t>(g, "left", S, w), right = read_column<std::int32_t>(g, "right", S, w);
  const auto threshold = read_column<float>(g, "threshold_mm", S, w);
  const auto off = read_column<float>(g, "offsets_px_m", 4 * S, w);
  st.division_mm = read_column<float>(g, "division_mm", static_cast<std::size_t>(leaves) * kDivisionDimensions, w);
  for (std::size_t i = 0; i < S; ++i)
    if (!std::isfinite(threshold[i])) throw core::Error(fmt::format("{}: 'threshold_mm' of node {} is {}", w, i, threshold[i]));
  for (std::size_t k = 0; k < off.size(); ++k)
    if (!std::isfinite(off[k]) || std::fabs(off[k]) > 1e6f) throw core::Error(fmt::format("{}: 'offsets_px_m' of node {} is {}", w, k / 4, off[k]));
  for (std::size_t k = 0; k < st.division_mm.size(); ++k)
    if (!std::isfinite(st.division_mm[k]) || std::fabs(st.division_mm[k]) > kMaxOffsetMm)
      throw core::Error(fmt::format("{}: 'division_mm' holds {} at division node {}, dimension {} (finite, |value| <= {} mm)", w,
                                    st.division_mm[k], k / kDivisionDimensions, k % kDivisionDimensions, kMaxOffsetMm));
  tree.nodes.resize(S);
  for (std::size_t i = 0; i < S; ++i)
    tree.nodes[i] = {{off[4 * i], off[4 * i + 1], off[4 * i + 2], off[4 * i + 3]}, threshold[i], {left[i], right[i]}};
  // Children point forward, so every walk ends; every division reference names a division node.
  auto check_ref = [&](forest::NodeRef r, std::int64_t from, const char* field) {
    if (forest::is_leaf(r) ? forest::leaf_of_ref(r) >= tree.leaf_count : (r >= static_cast<forest::NodeRef>(S) || r <= from))
      throw core::Error(fmt::format("{}: '{}' of node {} is {}, out of range", w, field, from, r));
  };
  check_ref(tree.root, -1, "root");
  for (std::size_t i = 0; i < S; ++i) {
    if (tree.kind[i] != static_cast<std::uint8_t>(forest::NodeKind::kBinaryTest))
      throw core::Error(fmt::format("{}: node {} has unknown kind {}", w, i, tree.kind[i]));
    check_ref(tree.nodes[i].child[0], static_cast<std::int64_t>(i), "left");
    check_ref(tree.nodes[i].child[1], static_cast<std::int64_t>(i), "right");
  }
  return st;
}
}  // namespace

void save_lrf(const std::filesystem::path& path, const LrfForest& f) {
  forest::check_training_camera(f.training_camera, path.string());
  const std::vector<int> stages = f.stage_vertices();
  if (f.trees.empty() || f.ltm.joint_count() != f.joint_count)
    throw core::Error(fmt::format("{}: the forest's tables do not fit together", path.string()));
  for (const auto& t : f.trees) {
    if (t.stages.size() != stages.size()) throw core::Error(fmt::format("{}: a tree has {} stages, the LTM {}", path.string(), t.stages.size(), stages.size()));
    for (const auto& s : t.stages)
      if (s.division_mm.size() != static_cast<std::size_t>(s.table.leaf_count) * kDivisionDimensions)
        throw core::Error(fmt::format("{}: a stage's division table does not fit its division nodes", path.string()));
  }
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kLrfKind, kLrfFormatVersion, f.provenance, f.training_data});
    core::h5::write_attribute(root, "parameters", f.settings.to_json().dump());
    core::h5::write_attribute(root, "feature", std::string(kFeature));
    core::h5::write_attribute(root, "joint_layout", f.joint_layout);
    core::h5::write_attribute(root, "joint_count", static_cast<std::int64_t>(f.joint_count));
    core::h5::write_attribute(root, "subsets", static_cast<std::int64_t>(f.subsets));
    core::h5::write_attribute(root, "tree_count", static_cast<std::int64_t>(f.trees.size()));
    core::h5::write_attribute(root, "ltm_distance", f.ltm_distance);
    core::h5::write_attribute(root, "ltm_fingerprint", f.ltm_fingerprint);
    H5::Group ltm = root.createGroup("ltm");
    write_ltm(ltm, f.ltm);
    H5::Group trees = core::h5::create_ordered_group(root, "trees");
    for (std::size_t t = 0; t < f.trees.size(); ++t) {
      H5::Group tg = core::h5::create_ordered_group(trees, std::to_string(t));
      for (std::size_t s = 0; s < stages.size(); ++s) {
        H5::Group sg = tg.createGroup(std::to_string(s));
        write_stage(sg, f.trees[t].stages[s]);
      }
    }
    datasets::h5::write_training_camera(root, f.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write model ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

LrfForest load_lrf(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  LrfForest f;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kLrfKind, {kLrfFormatVersion});
    f.provenance = header.provenance;
    f.training_data = header.training_data;
    try {
      f.settings = LrfSettings::from_json(nlohmann::json::parse(core::h5::read_string_attribute(root, "parameters", where)),
                                          where + ": attribute 'parameters'");
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'parameters' is not JSON ({})", where, e.what()));
    }
    if (core::h5::read_string_attribute(root, "feature", where) != kFeature)
      throw core::Error(fmt::format("{}: attribute 'feature' is not '{}'", where, kFeature));
    f.joint_layout = core::h5::read_string_attribute(root, "joint_layout", where);
    const auto names = datasets::benchmark_joint_set_names();
    if (std::find(names.begin(), names.end(), f.joint_layout) == names.end())
      throw core::Error(fmt::format("{}: attribute 'joint_layout' is '{}', not a known joint set", where, f.joint_layout));
    const std::int64_t J = core::h5::read_int_attribute(root, "joint_count", where);
    if (J != f.layout().size() || J < 2)
      throw core::Error(fmt::format("{}: attribute 'joint_count' is {}; joint set '{}' has {}", where, J, f.joint_layout, f.layout().size()));
    f.joint_count = static_cast<int>(J);
    const std::int64_t D = core::h5::read_int_attribute(root, "subsets", where);
    if (D < 2 || D > range::kSubsets.hi) throw core::Error(fmt::format("{}: attribute 'subsets' is {} (2 .. {})", where, D, range::kSubsets.hi));
    f.subsets = static_cast<int>(D);
    const std::int64_t tree_count = core::h5::read_int_attribute(root, "tree_count", where);
    if (tree_count < 1 || tree_count > range::kTrees.hi) throw core::Error(fmt::format("{}: attribute 'tree_count' is {}", where, tree_count));
    f.ltm_distance = core::h5::read_string_attribute(root, "ltm_distance", where);
    f.ltm_fingerprint = core::h5::read_string_attribute(root, "ltm_fingerprint", where);
    if (!root.nameExists("ltm")) throw core::Error(fmt::format("{}: missing group 'ltm'", where));
    f.ltm = read_ltm(root.openGroup("ltm"), f.joint_count, where + ": ltm");
    const std::vector<int> stages = f.stage_vertices();
    if (!root.nameExists("trees")) throw core::Error(fmt::format("{}: missing group 'trees'", where));
    H5::Group trees = root.openGroup("trees");
    for (std::int64_t t = 0; t < tree_count; ++t) {
      const std::string tn = std::to_string(t);
      if (!trees.nameExists(tn)) throw core::Error(fmt::format("{}: missing group 'trees/{}'", where, tn));
      H5::Group tg = trees.openGroup(tn);
      LrfTree tree;
      for (std::size_t s = 0; s < stages.size(); ++s) {
        const std::string sn = std::to_string(s);
        if (!tg.nameExists(sn)) throw core::Error(fmt::format("{}: missing group 'trees/{}/{}'", where, tn, sn));
        tree.stages.push_back(read_stage(tg.openGroup(sn), stages[s], fmt::format("{}: tree {} stage {}", where, t, s)));
      }
      f.trees.push_back(std::move(tree));
    }
    f.training_camera = datasets::h5::read_training_camera(root, where);
    forest::check_training_camera(f.training_camera, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read model ({})", where, e.getDetailMsg()));
  }
  return f;
}

}  // namespace hf::lrf
