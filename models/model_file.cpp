#include "models/model_file.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hf::models {

void write_model_header(H5::H5Object& root, const ModelFileHeader& header) {
  core::h5::write_attribute(root, "magic", std::string(kModelMagic));
  core::h5::write_attribute(root, "kind", header.kind);
  core::h5::write_attribute(root, "format_version", static_cast<std::int64_t>(header.format_version));
  core::h5::write_provenance(root, header.provenance);
  core::h5::write_attribute(root, "training_data", header.training_data.dump());
}

namespace {
void check_magic(const H5::H5Object& root, const std::string& where) {
  if (!core::h5::has_attribute(root, "magic") || core::h5::read_string_attribute(root, "magic", where) != kModelMagic)
    throw core::Error(fmt::format("{}: not a handforge model file (attribute 'magic' is not '{}')", where, kModelMagic));
}
}  // namespace

std::string read_model_kind(const std::filesystem::path& path) {
  const H5::H5File file = core::h5::open_read(path);
  const H5::Group root = file.openGroup("/");
  check_magic(root, path.string());
  return core::h5::read_string_attribute(root, "kind", path.string());
}

ModelFileHeader read_model_header(const H5::H5Object& root, const std::filesystem::path& path,
                                  const std::string& expected_kind, const std::vector<int>& supported_versions) {
  const std::string where = path.string();
  check_magic(root, where);
  ModelFileHeader h;
  h.kind = core::h5::read_string_attribute(root, "kind", where);
  if (h.kind != expected_kind)
    throw core::Error(fmt::format("{}: model kind '{}' where '{}' was expected", where, h.kind, expected_kind));
  h.format_version = static_cast<int>(core::h5::read_int_attribute(root, "format_version", where));
  if (std::find(supported_versions.begin(), supported_versions.end(), h.format_version) == supported_versions.end())
    throw core::Error(fmt::format("{}: {} format_version {} is not supported (this build reads {})", where, h.kind,
                            h.format_version, fmt::join(supported_versions, ", ")));
  h.provenance = core::h5::read_provenance(root, where);
  const std::string td = core::h5::read_string_attribute(root, "training_data", where);
  try {
    h.training_data = nlohmann::json::parse(td);
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: attribute 'training_data' is not JSON ({})", where, e.what()));
  }
  return h;
}

}  // namespace hf::models
