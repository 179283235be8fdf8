#pragma once
// The header every handforge model file shares, whatever the model family. Schema (HDF5 root
// attributes):
//
//   magic           "handforge-model" (identifies the file as a model of this project)
//   kind            model family, e.g. "hand-part-rdf"; a reader refuses any other kind
//   format_version  integer, bumped whenever the layout of that kind changes; readers list the
//                   versions they understand and refuse others with a one-line error
//   tool, version, git_revision, seed, config   the provenance (datasets/core/provenance.hpp)
//   training_data   JSON text: what the model was trained on (path, frame count, the pack's own
//                   provenance, a content fingerprint)
//
// Model-specific groups and datasets sit beside these attributes; each family documents its own
// layout next to its reader and writer.
#include "datasets/core/provenance.hpp"

#include <H5Cpp.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::models {

inline constexpr const char* kModelMagic = "handforge-model";

struct ModelFileHeader {
  std::string kind;
  int format_version = 0;
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();
};

void write_model_header(H5::H5Object& root, const ModelFileHeader& header);

// The kind the model file at `path` states, for choosing the family that reads it. Throws hf::core::Error
// naming `path` when the file is missing, not HDF5, or not a handforge model file (no magic).
std::string read_model_kind(const std::filesystem::path& path);

// Reads and checks the header: throws hf::core::Error naming `path` when the magic is missing, the kind
// differs from `expected_kind`, or the version is not one of `supported_versions`.
ModelFileHeader read_model_header(const H5::H5Object& root, const std::filesystem::path& path,
                                  const std::string& expected_kind, const std::vector<int>& supported_versions);

}  // namespace hf::models
