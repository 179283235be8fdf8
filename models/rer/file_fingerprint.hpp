#pragma once
// A file's content fingerprint: FNV-1a 64 over its bytes, as 16 hex digits. The RER model names the
// tracker (and the tracker's forest) it was trained with by path and by this fingerprint, and its
// predictor refuses a tracker whose bytes differ.
#include <filesystem>
#include <string>

namespace hf::rer {

// Throws hf::core::Error naming the file when it cannot be read.
std::string file_fingerprint_fnv1a(const std::filesystem::path& path);

}  // namespace hf::rer
