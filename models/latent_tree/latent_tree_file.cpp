#include "models/latent_tree/latent_tree_file.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/physical_limits.hpp"
#include "models/latent_tree/sample_checks.hpp"
#include "models/model_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hf::latent_tree {

namespace {

void check_contents(const LatentTreeFile& m, const std::string& where) {
  const int J = m.tree.joint_count();
  if (J < 2 || m.tree.vertex_count() != 2 * J - 1)
    throw core::Error(fmt::format("{}: the tree has {} joints and {} vertices (2J - 1, J >= 2)", where, J, m.tree.vertex_count()));
  const datasets::JointLayout& layout = datasets::benchmark_joints(m.joint_layout).layout;
  if (m.joint_names != layout.joint_names() || static_cast<int>(m.joint_names.size()) != J)
    throw core::Error(fmt::format("{}: attribute 'joint_names' is not the {} joints of layout '{}'", where, J, m.joint_layout));
  if (m.distance == DistanceKind::kRandom) {
    if (m.observable_distance.size() != 0) throw core::Error(fmt::format("{}: a random tree has no 'observable_distance'", where));
  } else {
    if (m.observable_distance.rows() != J + 1)
      throw core::Error(fmt::format("{}: dataset 'observable_distance' is {} x {} where {} x {} was expected", where,
                                    m.observable_distance.rows(), m.observable_distance.cols(), J + 1, J + 1));
    check_distance_matrix(m.observable_distance, where + ": dataset 'observable_distance'");
  }
  datasets::check_camera(m.training_camera, where + ": training_camera");
}

std::vector<std::int32_t> read_ints(const H5::Group& g, const std::string& name, std::size_t expected, const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<std::int32_t> v = core::h5::read_dataset<std::int32_t>(g, name, &dims, where);
  if (dims.size() != 1 || v.size() != expected)
    throw core::Error(fmt::format("{}: dataset '{}' holds {} values where {} were expected", where, name, v.size(), expected));
  return v;
}

}  // namespace

void save_latent_tree(const std::filesystem::path& path, const LatentTreeFile& m) {
  const std::string where = path.string();
  check_contents(m, where);
  const int V = m.tree.vertex_count(), J = m.tree.joint_count();
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kLatentTreeKind, kLatentTreeFormatVersion, m.provenance, m.training_data});
    core::h5::write_attribute(root, "distance", std::string(distance_name(m.distance)));
    core::h5::write_attribute(root, "joint_layout", m.joint_layout);
    core::h5::write_attribute(root, "joint_names", nlohmann::json(m.joint_names).dump());
    core::h5::write_attribute(root, "joint_count", static_cast<std::int64_t>(J));
    core::h5::write_attribute(root, "vertex_count", static_cast<std::int64_t>(V));
    std::vector<std::uint8_t> kind(V);
    std::vector<std::int32_t> joint(V), parent(V), left(V), right(V), offset = {0}, below;
    for (int v = 0; v < V; ++v) {
      const LatentTreeVertex& x = m.tree.vertex(v);
      kind[v] = static_cast<std::uint8_t>(x.kind), joint[v] = x.joint, parent[v] = x.parent;
      left[v] = x.children[0], right[v] = x.children[1];
      for (int j : m.tree.descendant_joints(v)) below.push_back(j);
      offset.push_back(static_cast<std::int32_t>(below.size()));
    }
    H5::Group g = root.createGroup("vertices");
    const std::vector<hsize_t> dims = {static_cast<hsize_t>(V)};
    core::h5::write_dataset(g, "kind", dims, kind.data());
    core::h5::write_dataset(g, "joint", dims, joint.data());
    core::h5::write_dataset(g, "parent", dims, parent.data());
    core::h5::write_dataset(g, "left", dims, left.data());
    core::h5::write_dataset(g, "right", dims, right.data());
    core::h5::write_dataset(g, "descendant_offset", {static_cast<hsize_t>(V + 1)}, offset.data());
    core::h5::write_dataset(g, "descendant_joints", {static_cast<hsize_t>(below.size())}, below.data());
    if (m.distance != DistanceKind::kRandom) {
      // Row-major, as HDF5 stores it (Eigen's default is column-major; the matrix is symmetric anyway).
      std::vector<double> d(static_cast<std::size_t>((J + 1) * (J + 1)));
      for (int i = 0; i <= J; ++i)
        for (int j = 0; j <= J; ++j) d[static_cast<std::size_t>(i * (J + 1) + j)] = m.observable_distance(i, j);
      core::h5::write_dataset(root, "observable_distance", {static_cast<hsize_t>(J + 1), static_cast<hsize_t>(J + 1)}, d.data());
    }
    datasets::h5::write_training_camera(root, m.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write model ({})", where, core::h5::failure_cause(e)));
  }
  file.commit();
}

LatentTreeFile load_latent_tree(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  LatentTreeFile m;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kLatentTreeKind, {kLatentTreeFormatVersion});
    m.provenance = header.provenance;
    m.training_data = header.training_data;
    const std::string distance = core::h5::read_string_attribute(root, "distance", where);
    const auto kind_of_distance = distance_from_name(distance);
    if (!kind_of_distance)
      throw core::Error(fmt::format("{}: attribute 'distance' is '{}' (one of {})", where, distance, fmt::join(distance_names(), ", ")));
    m.distance = *kind_of_distance;
    m.joint_layout = core::h5::read_string_attribute(root, "joint_layout", where);
    const auto known = datasets::benchmark_joint_set_names();
    if (std::find(known.begin(), known.end(), m.joint_layout) == known.end())
      throw core::Error(fmt::format("{}: attribute 'joint_layout' is '{}' (one of {})", where, m.joint_layout, fmt::join(known, ", ")));
    try {
      m.joint_names = nlohmann::json::parse(core::h5::read_string_attribute(root, "joint_names", where)).get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'joint_names' is not a JSON list of names ({})", where, e.what()));
    }
    const std::int64_t J = core::h5::read_int_attribute(root, "joint_count", where);
    const std::int64_t V = core::h5::read_int_attribute(root, "vertex_count", where);
    if (J < 2 || J > 1000 || J != static_cast<std::int64_t>(m.joint_names.size()))
      throw core::Error(fmt::format("{}: attribute 'joint_count' is {} for {} joint names", where, J, m.joint_names.size()));
    if (V != 2 * J - 1) throw core::Error(fmt::format("{}: attribute 'vertex_count' is {} (2 joint_count - 1 = {})", where, V, 2 * J - 1));
    if (!root.nameExists("vertices")) throw core::Error(fmt::format("{}: missing group 'vertices'", where));
    const H5::Group g = root.openGroup("vertices");
    const std::string vw = where + ": vertices";
    std::vector<hsize_t> dims;
    const std::vector<std::uint8_t> kind = core::h5::read_dataset<std::uint8_t>(g, "kind", &dims, vw);
    if (dims.size() != 1 || static_cast<std::int64_t>(kind.size()) != V)
      throw core::Error(fmt::format("{}: dataset 'kind' holds {} values where {} were expected", vw, kind.size(), V));
    const auto n = static_cast<std::size_t>(V);
    const auto joint = read_ints(g, "joint", n, vw), parent = read_ints(g, "parent", n, vw);
    const auto left = read_ints(g, "left", n, vw), right = read_ints(g, "right", n, vw);
    const auto offset = read_ints(g, "descendant_offset", n + 1, vw);
    std::vector<hsize_t> bd;
    const auto below = core::h5::read_dataset<std::int32_t>(g, "descendant_joints", &bd, vw);
    // The tree from kind, joint, left and right; the other tables must agree with it.
    RootedTreeSketch sketch;
    for (std::size_t v = 0; v < n; ++v) {
      int label = kLatentLabel;
      if (kind[v] == static_cast<std::uint8_t>(VertexKind::kJoint)) label = joint[v];
      else if (kind[v] == static_cast<std::uint8_t>(VertexKind::kCentroid)) label = kCentroidLabel;
      else if (kind[v] != static_cast<std::uint8_t>(VertexKind::kLatent)) throw core::Error(fmt::format("{}: vertex {} has kind {}", vw, v, kind[v]));
      if (label >= 0 && label >= J) throw core::Error(fmt::format("{}: vertex {} names joint {} of {}", vw, v, label, J));
      std::vector<int> children;
      for (const std::int32_t c : {left[v], right[v]})
        if (c != -1) children.push_back(c);
      sketch.add(label, children);
    }
    m.tree = make_latent_tree(sketch, static_cast<int>(J), vw);
    for (std::size_t v = 0; v < n; ++v) {
      const LatentTreeVertex& x = m.tree.vertex(static_cast<int>(v));
      if (x.parent != parent[v] || x.children[0] != left[v] || x.children[1] != right[v] || x.joint != (kind[v] == 1 ? joint[v] : -1) ||
          static_cast<std::uint8_t>(x.kind) != kind[v])
        throw core::Error(fmt::format("{}: vertex {} is not in breadth-first order or its parent disagrees with its children", vw, v));
      const auto& d = m.tree.descendant_joints(static_cast<int>(v));
      if (offset[v] < 0 || offset[v + 1] < offset[v] || static_cast<std::size_t>(offset[v + 1]) > below.size() ||
          !std::equal(d.begin(), d.end(), below.begin() + offset[v], below.begin() + offset[v + 1]) ||
          static_cast<std::size_t>(offset[v + 1] - offset[v]) != d.size())
        throw core::Error(fmt::format("{}: the descendant joints of vertex {} disagree with the tree", vw, v));
    }
    if (static_cast<std::size_t>(offset[n]) != below.size())
      throw core::Error(fmt::format("{}: dataset 'descendant_joints' holds {} values where {} were expected", vw, below.size(), offset[n]));
    if (m.distance != DistanceKind::kRandom) {
      if (!root.nameExists("observable_distance")) throw core::Error(fmt::format("{}: missing dataset 'observable_distance'", where));
      std::vector<hsize_t> dd;
      const auto d = core::h5::read_dataset<double>(root, "observable_distance", &dd, where);
      if (dd.size() != 2 || dd[0] != static_cast<hsize_t>(J + 1) || dd[1] != static_cast<hsize_t>(J + 1))
        throw core::Error(fmt::format("{}: dataset 'observable_distance' must be [{}, {}]", where, J + 1, J + 1));
      m.observable_distance.resize(J + 1, J + 1);
      for (std::int64_t i = 0; i <= J; ++i)
        for (std::int64_t j = 0; j <= J; ++j) m.observable_distance(i, j) = d[static_cast<std::size_t>(i * (J + 1) + j)];
    } else if (root.nameExists("observable_distance")) {
      throw core::Error(fmt::format("{}: a random tree has no 'observable_distance'", where));
    }
    m.training_camera = datasets::h5::read_training_camera(root, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read model ({})", where, e.getDetailMsg()));
  }
  check_contents(m, where);
  return m;
}

}  // namespace hf::latent_tree
