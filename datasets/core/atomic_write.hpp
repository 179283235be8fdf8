#pragma once
// Text outputs (JSON, CSV, SVG, community-format predictions) are written to `<path>.tmp` and
// renamed, so a failed run never leaves a half-written file.
#include <filesystem>
#include <string_view>

namespace hf::core {

void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace hf::core
