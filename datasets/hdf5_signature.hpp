#pragma once
// Telling an HDF5 file (dataset pack, predictions) from a community text file before opening it.
#include <filesystem>

namespace hf::datasets {

// True when the file starts with the 8-byte HDF5 signature "\x89HDF\r\n\x1a\n" (HDF5 file format
// specification, section II.A, superblock at offset 0); community text files do not.
bool is_hdf5_file(const std::filesystem::path& path);

}  // namespace hf::datasets
