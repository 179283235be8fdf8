#include "models/rer/rer_model_file.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"
#include "models/rer/perturbed_samples.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::rer {

namespace {

// A tier trained here or read from a version-1 file; one read from version 2 has only w and c.
bool has_pca_and_ridge(const Tier& t) { return t.pca.basis.size() > 0 || t.ridge.r.size() > 0; }

void check_model(const RerModel& m, const std::string& where) {
  m.settings.check(where);
  if (!std::isfinite(m.depth_range_mm) || m.depth_range_mm <= 0 || m.depth_range_mm > 2000)
    throw core::Error(fmt::format("{}: depth_range_mm must be in (0, 2000], not {}", where, m.depth_range_mm));
  const Eigen::Index d = static_cast<Eigen::Index>(21) * m.settings.features.features_per_joint;
  if (m.offsets_mm.cols() != d)
    throw core::Error(fmt::format("{}: offsets_mm has {} offsets, not 21 x features_per_joint = {}", where, m.offsets_mm.cols(), d));
  if (!m.offsets_mm.allFinite() || m.offsets_mm.colwise().norm().maxCoeff() > m.settings.features.radius_mm * (1 + 1e-5))
    throw core::Error(fmt::format("{}: offsets_mm must be finite and within radius_mm {}", where, m.settings.features.radius_mm));
  if (m.tiers.size() != static_cast<std::size_t>(m.settings.cascade.tiers))
    throw core::Error(fmt::format("{}: {} tiers, but the settings say {}", where, m.tiers.size(), m.settings.cascade.tiers));
  for (std::size_t k = 0; k < m.tiers.size(); ++k) {
    const Tier& t = m.tiers[k];
    const Eigen::Index c = t.pca.variance.size();
    const std::string tier = fmt::format("{}: tier {}", where, k);
    if (c < 1) throw core::Error(fmt::format("{}: no PCA variances (need c >= 1 components)", tier));
    if (has_pca_and_ridge(t)) {
      if (t.pca.basis.rows() != d || t.pca.basis.cols() != c || t.pca.mean.size() != d)
        throw core::Error(fmt::format("{}: PCA of {} x {} with mean {} and {} variances (need D = {} rows, c >= 1)", tier, t.pca.basis.rows(),
                                      t.pca.basis.cols(), t.pca.mean.size(), c, d));
      if (t.ridge.r.rows() != kStateSize || t.ridge.r.cols() != c || t.ridge.b.size() != kStateSize)
        throw core::Error(fmt::format("{}: ridge_r is {} x {} and ridge_b {}, not {} x {} and {}", tier, t.ridge.r.rows(), t.ridge.r.cols(),
                                      t.ridge.b.size(), kStateSize, c, kStateSize));
      if (!t.pca.basis.allFinite() || !t.pca.mean.allFinite() || !t.ridge.r.allFinite() || !t.ridge.b.allFinite())
        throw core::Error(fmt::format("{}: non-finite values", tier));
    }
    if (t.w.rows() != kStateSize || t.w.cols() != d || t.c.size() != kStateSize)
      throw core::Error(fmt::format("{}: w is {} x {} and c {}, not {} x {} and {}", tier, t.w.rows(), t.w.cols(), t.c.size(), kStateSize, d,
                                    kStateSize));
    if (!t.w.allFinite() || !t.c.allFinite() || !t.pca.variance.allFinite() || !std::isfinite(t.pca.total_variance))
      throw core::Error(fmt::format("{}: non-finite values", tier));
    if (t.pca.variance.minCoeff() < 0 || t.pca.total_variance < t.pca.variance.sum() * (1 - 1e-9))
      throw core::Error(fmt::format("{}: PCA variances must be non-negative and at most total_variance", tier));
  }
}

template <typename T>
std::vector<T> read_exact(const H5::Group& g, const std::string& name, const std::vector<hsize_t>& dims, const std::string& where) {
  std::vector<hsize_t> got;
  std::vector<T> v = core::h5::read_dataset<T>(g, name, &got, where);
  if (got != dims) {
    std::string want, have;
    for (hsize_t x : dims) want += fmt::format("{}{}", want.empty() ? "" : " x ", x);
    for (hsize_t x : got) have += fmt::format("{}{}", have.empty() ? "" : " x ", x);
    throw core::Error(fmt::format("{}: dataset '{}' is {}, not {}", where, name, have, want));
  }
  return v;
}

}  // namespace

void save_rer_model(const std::filesystem::path& path, const RerModel& m, RerStorage storage) {
  const std::string where = path.string();
  check_model(m, where);
  const bool folded = storage == RerStorage::kFolded;
  if (!folded)
    for (const Tier& t : m.tiers)
      if (!has_pca_and_ridge(t))
        throw core::Error(fmt::format("{}: the model's tiers hold no PCA basis (read from a version-2 file): it can only be saved folded", where));
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kRerKind, folded ? kRerFormatVersion : kRerPcaFormatVersion, m.provenance, m.training_data});
    core::h5::write_attribute(root, "settings", m.settings.to_json().dump());
    core::h5::write_attribute(root, "depth_range_mm", m.depth_range_mm);
    core::h5::write_attribute(root, "tracker_model", std::filesystem::absolute(m.tracker.tracker_model).lexically_normal().string());
    core::h5::write_attribute(root, "tracker_fnv1a", m.tracker.tracker_fnv1a);
    core::h5::write_attribute(root, "forest_fnv1a", m.tracker.forest_fnv1a);
    core::h5::write_attribute(root, "training_report", m.training_report.dump());
    const auto d = static_cast<hsize_t>(m.offsets_mm.cols());
    core::h5::write_dataset(root, "offsets_mm", {d, 2}, m.offsets_mm.data());
    H5::Group tiers = core::h5::create_ordered_group(root, "tiers");
    for (std::size_t k = 0; k < m.tiers.size(); ++k) {
      const Tier& t = m.tiers[k];
      H5::Group g = tiers.createGroup(std::to_string(k));
      const auto c = static_cast<hsize_t>(t.pca.variance.size());
      core::h5::write_dataset(g, "pca_variance", {c}, t.pca.variance.data());
      core::h5::write_attribute(g, "total_variance", t.pca.total_variance);
      if (folded) {
        // Row-major 63 × D on disk: Eigen's column-major D × 63, the transpose.
        const Eigen::MatrixXf w_t = t.w.transpose();
        core::h5::write_dataset(g, "w", {static_cast<hsize_t>(kStateSize), d}, w_t.data(), {static_cast<hsize_t>(kStateSize), std::min<hsize_t>(d, 4096)});
        core::h5::write_dataset(g, "c", {static_cast<hsize_t>(kStateSize)}, t.c.data());
        continue;
      }
      core::h5::write_dataset(g, "pca_mean", {d}, t.pca.mean.data());
      // Row-major D × c on disk: the transpose of Eigen's column-major c × D.
      const Eigen::MatrixXf basis_t = t.pca.basis.transpose().cast<float>();
      core::h5::write_dataset(g, "pca_basis", {d, c}, basis_t.data(), {std::min<hsize_t>(d, 4096), c});
      const Eigen::MatrixXd r_t = t.ridge.r.transpose();
      core::h5::write_dataset(g, "ridge_r", {static_cast<hsize_t>(kStateSize), c}, r_t.data());
      core::h5::write_dataset(g, "ridge_b", {static_cast<hsize_t>(kStateSize)}, t.ridge.b.data());
    }
    datasets::h5::write_training_camera(root, m.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write the RER model ({})", where, core::h5::failure_cause(e)));
  }
  file.commit();
}

RerModel load_rer_model(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  RerModel m;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kRerKind, {kRerPcaFormatVersion, kRerFormatVersion});
    const bool folded = header.format_version == kRerFormatVersion;
    m.provenance = header.provenance;
    m.training_data = header.training_data;
    auto json_attribute = [&](const char* name) {
      try {
        return nlohmann::json::parse(core::h5::read_string_attribute(root, name, where));
      } catch (const nlohmann::json::exception& e) {
        throw core::Error(fmt::format("{}: attribute '{}' is not JSON ({})", where, name, e.what()));
      }
    };
    m.settings = RerSettings::from_json(json_attribute("settings"), where + " attribute 'settings'");
    m.training_report = json_attribute("training_report");
    m.depth_range_mm = core::h5::read_double_attribute(root, "depth_range_mm", where);
    m.tracker.tracker_model = core::h5::read_string_attribute(root, "tracker_model", where);
    if (m.tracker.tracker_model.is_relative()) m.tracker.tracker_model = path.parent_path() / m.tracker.tracker_model;
    m.tracker.tracker_fnv1a = core::h5::read_string_attribute(root, "tracker_fnv1a", where);
    m.tracker.forest_fnv1a = core::h5::read_string_attribute(root, "forest_fnv1a", where);
    for (const std::string* h : {&m.tracker.tracker_fnv1a, &m.tracker.forest_fnv1a})
      if (h->size() != 16 || h->find_first_not_of("0123456789abcdef") != std::string::npos)
        throw core::Error(fmt::format("{}: fingerprint '{}' is not 16 hex digits", where, *h));
    const auto d = static_cast<hsize_t>(21) * static_cast<hsize_t>(m.settings.features.features_per_joint);
    const std::vector<float> offsets = read_exact<float>(root, "offsets_mm", {d, 2}, where);
    m.offsets_mm = Eigen::Map<const Eigen::Matrix2Xf>(offsets.data(), 2, static_cast<Eigen::Index>(d));
    if (!root.nameExists("tiers")) throw core::Error(fmt::format("{}: no /tiers group", where));
    const H5::Group tiers = root.openGroup("tiers");
    if (tiers.getNumObjs() != static_cast<hsize_t>(m.settings.cascade.tiers))
      throw core::Error(fmt::format("{}: /tiers holds {} tiers, but the settings say {}", where, tiers.getNumObjs(), m.settings.cascade.tiers));
    for (int k = 0; k < m.settings.cascade.tiers; ++k) {
      const std::string name = std::to_string(k), at = fmt::format("{} /tiers/{}", where, k);
      if (!tiers.nameExists(name)) throw core::Error(fmt::format("{}: no /tiers/{} group", where, k));
      const H5::Group g = tiers.openGroup(name);
      Tier t;
      std::vector<hsize_t> dims;
      const std::vector<double> variance = core::h5::read_dataset<double>(g, "pca_variance", &dims, at);
      if (dims.size() != 1 || dims[0] < 1) throw core::Error(fmt::format("{}: pca_variance must be a non-empty vector", at));
      const hsize_t c = dims[0];
      t.pca.variance = Eigen::Map<const Eigen::VectorXd>(variance.data(), static_cast<Eigen::Index>(c));
      t.pca.total_variance = core::h5::read_double_attribute(g, "total_variance", at);
      if (folded) {
        const std::vector<float> w = read_exact<float>(g, "w", {static_cast<hsize_t>(kStateSize), d}, at);
        t.w = Eigen::Map<const Eigen::MatrixXf>(w.data(), static_cast<Eigen::Index>(d), kStateSize).transpose();
        const std::vector<float> cv = read_exact<float>(g, "c", {static_cast<hsize_t>(kStateSize)}, at);
        t.c = Eigen::Map<const Eigen::VectorXf>(cv.data(), kStateSize);
        m.tiers.push_back(std::move(t));
        continue;
      }
      const std::vector<double> mean = read_exact<double>(g, "pca_mean", {d}, at);
      t.pca.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(d));
      const std::vector<float> basis = read_exact<float>(g, "pca_basis", {d, c}, at);
      t.pca.basis = Eigen::Map<const Eigen::MatrixXf>(basis.data(), static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(d)).transpose().cast<double>();
      const std::vector<double> r = read_exact<double>(g, "ridge_r", {static_cast<hsize_t>(kStateSize), c}, at);
      t.ridge.r = Eigen::Map<const Eigen::MatrixXd>(r.data(), static_cast<Eigen::Index>(c), kStateSize).transpose();
      const std::vector<double> b = read_exact<double>(g, "ridge_b", {static_cast<hsize_t>(kStateSize)}, at);
      t.ridge.b = Eigen::Map<const Eigen::VectorXd>(b.data(), kStateSize);
      t.fold();  // sizes read exactly above; check_model below finds non-finite values
      m.tiers.push_back(std::move(t));
    }
    m.training_camera = datasets::h5::read_training_camera(root, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read the RER model ({})", where, core::h5::failure_cause(e)));
  }
  check_model(m, where);
  return m;
}

}  // namespace hf::rer
