#include "models/retrieval/retrieval_file.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/hand/hand_pose.hpp"
#include "models/model_file.hpp"

#include <fmt/format.h>

namespace hf::retrieval {

namespace {
template <typename T>
void write_table(H5::Group& g, const std::string& name, const std::vector<T>& v, std::size_t row) {
  const hsize_t rows = v.size() / row;
  std::vector<hsize_t> dims = {rows}, chunk;
  if (row > 1) dims.push_back(row);
  if (rows > 0) chunk = row == 1 ? std::vector<hsize_t>{std::min<hsize_t>(rows, 65536)} : std::vector<hsize_t>{std::min<hsize_t>(rows, std::max<hsize_t>(1, 262144 / row)), row};
  core::h5::write_dataset(g, name, dims, v.data(), chunk);
}

template <typename T>
std::vector<T> read_table(const H5::Group& g, const std::string& name, std::size_t row, const std::string& where) {
  std::vector<hsize_t> dims;
  std::vector<T> v = core::h5::read_dataset<T>(g, name, &dims, where);
  const bool ok = row == 1 ? dims.size() == 1 : (dims.size() == 2 && dims[1] == row);
  if (!ok) throw core::Error(fmt::format("{}: dataset '{}' must be [rows{}]", where, name, row == 1 ? "" : fmt::format(", {}", row)));
  return v;
}

void write_pca(H5::Group& root, const char* name, const Pca& p) {
  H5::Group g = root.createGroup(name);
  std::vector<float> mean(p.mean.data(), p.mean.data() + p.mean.size());
  std::vector<float> axes(static_cast<std::size_t>(p.axes.size()));
  for (int c = 0; c < p.dimension(); ++c)
    for (int r = 0; r < p.input_dimension(); ++r) axes[static_cast<std::size_t>(c) * p.input_dimension() + r] = p.axes(r, c);
  std::vector<float> variance(p.variance.data(), p.variance.data() + p.variance.size());
  write_table(g, "mean", mean, 1);
  write_table(g, "axes", axes, static_cast<std::size_t>(p.input_dimension()));
  write_table(g, "variance", variance, 1);
}

Pca read_pca(const H5::Group& root, const char* name, std::size_t input, const std::string& where) {
  const std::string w = fmt::format("{}: {}", where, name);
  if (!root.nameExists(name)) throw core::Error(fmt::format("{}: missing group '{}'", where, name));
  H5::Group g = root.openGroup(name);
  const auto mean = read_table<float>(g, "mean", 1, w);
  const auto axes = read_table<float>(g, "axes", input, w);
  const auto variance = read_table<float>(g, "variance", 1, w);
  if (mean.size() != input || axes.size() != variance.size() * input || variance.empty())
    throw core::Error(fmt::format("{}: mean holds {} values, axes {} rows, variance {} (expected {} inputs)", w, mean.size(),
                                  axes.size() / input, variance.size(), input));
  Pca p;
  p.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), static_cast<Eigen::Index>(mean.size()));
  p.axes.resize(static_cast<Eigen::Index>(input), static_cast<Eigen::Index>(variance.size()));
  for (std::size_t c = 0; c < variance.size(); ++c)
    for (std::size_t r = 0; r < input; ++r) p.axes(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = axes[c * input + r];
  p.variance = Eigen::Map<const Eigen::VectorXf>(variance.data(), static_cast<Eigen::Index>(variance.size()));
  return p;
}

nlohmann::json parse_attribute(const H5::H5Object& root, const char* name, const std::string& where) {
  try {
    return nlohmann::json::parse(core::h5::read_string_attribute(root, name, where));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: attribute '{}' is not JSON ({})", where, name, e.what()));
  }
}
}  // namespace

nlohmann::json tiny_settings_json(const TinyImageSettings& s) {
  return {{"box_mm", s.box_mm}, {"edge_step_mm", s.edge_step_mm}, {"min_hand_px", s.min_hand_px}};
}

nlohmann::json segmentation_json(const segmentation::HandRegionSettings& s) {
  return {{"strategy", segmentation::to_string(s.strategy)}, {"radius_mm", s.radius_mm}, {"depth_step_mm", s.depth_step_mm},
          {"depth_extent_mm", s.depth_extent_mm}, {"min_component_px", s.min_component_px}, {"bottom_rows", s.bottom_rows}};
}

void save_retrieval_database(const std::filesystem::path& path, const RetrievalDatabase& db) {
  db.check(path.string());
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kRetrievalKind, kRetrievalFormatVersion, db.provenance, db.training_data});
    core::h5::write_attribute(root, "tiny_image", tiny_settings_json(db.tiny).dump());
    core::h5::write_attribute(root, "segmentation", segmentation_json(db.segmentation).dump());
    core::h5::write_attribute(root, "joint_layout", std::string("canonical"));
    core::h5::write_attribute(root, "joint_count", static_cast<std::int64_t>(db.joint_count));
    write_table(root, "poses", db.poses, hand::kPoseDofs);
    write_table(root, "joints_mm", db.joints_mm, 3 * static_cast<std::size_t>(db.joint_count));
    write_table(root, "edges", db.edges, kPackedEdgeBytes);
    write_table(root, "small_entries", db.small_entries, 1);
    write_table(root, "small_tiny", db.small_tiny, kTinyPixels);
    write_pca(root, "image_pca", db.image_pca);
    write_pca(root, "pose_pca", db.pose_pca);
    datasets::h5::write_training_camera(root, db.camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write the retrieval database ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

RetrievalDatabase load_retrieval_database(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  RetrievalDatabase db;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kRetrievalKind, {kRetrievalFormatVersion});
    db.provenance = header.provenance;
    db.training_data = header.training_data;
    const nlohmann::json t = parse_attribute(root, "tiny_image", where);
    db.tiny.box_mm = t.at("box_mm"), db.tiny.edge_step_mm = t.at("edge_step_mm"), db.tiny.min_hand_px = t.at("min_hand_px");
    const nlohmann::json s = parse_attribute(root, "segmentation", where);
    db.segmentation.strategy = segmentation::hand_region_strategy(s.at("strategy").get<std::string>());
    if (db.segmentation.strategy == segmentation::HandRegionStrategy::kJointRadius)
      throw core::Error(fmt::format("{}: segmentation 'joint-radius' reads the ground truth; a query may not", where));
    db.segmentation.radius_mm = s.at("radius_mm"), db.segmentation.depth_step_mm = s.at("depth_step_mm");
    db.segmentation.depth_extent_mm = s.at("depth_extent_mm"), db.segmentation.min_component_px = s.at("min_component_px");
    db.segmentation.bottom_rows = s.at("bottom_rows");
    const std::string layout = core::h5::read_string_attribute(root, "joint_layout", where);
    if (layout != "canonical") throw core::Error(fmt::format("{}: attribute 'joint_layout' is '{}', not 'canonical'", where, layout));
    const std::int64_t J = core::h5::read_int_attribute(root, "joint_count", where);
    if (J != static_cast<std::int64_t>(datasets::canonical_layout().size()))
      throw core::Error(fmt::format("{}: attribute 'joint_count' is {}; the canonical layout has {}", where, J,
                                    datasets::canonical_layout().size()));
    db.joint_count = static_cast<int>(J);
    db.poses = read_table<float>(root, "poses", hand::kPoseDofs, where);
    db.joints_mm = read_table<float>(root, "joints_mm", 3 * static_cast<std::size_t>(J), where);
    db.edges = read_table<std::uint8_t>(root, "edges", kPackedEdgeBytes, where);
    db.small_entries = read_table<std::uint32_t>(root, "small_entries", 1, where);
    db.small_tiny = read_table<std::uint8_t>(root, "small_tiny", kTinyPixels, where);
    db.image_pca = read_pca(root, "image_pca", kTinyPixels, where);
    db.pose_pca = read_pca(root, "pose_pca", 3 * static_cast<std::size_t>(J), where);
    db.camera = datasets::h5::read_training_camera(root, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read the retrieval database ({})", where, e.getDetailMsg()));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: malformed JSON attribute ({})", where, e.what()));
  }
  db.check(where);
  return db;
}

}  // namespace hf::retrieval
