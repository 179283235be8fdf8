#pragma once
// Ground truth from any hf::FrameSource, chosen by name: the dataset loaders of datasets/ and the
// HDF5 dataset pack. hf-eval calls this for a --gt that is a dataset root or a pack file.
#include "datasets/frame.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hf::eval {

// Opens `root` as dataset `dataset` ("pack" for an HDF5 dataset pack file), split "test" or
// "train". Returns nullptr when no loader for `dataset` is built in; throws hf::Error when the
// loader exists but fails (missing files, bad labels).
std::unique_ptr<FrameSource> open_frame_source(std::string_view dataset, const std::filesystem::path& root,
                                               std::string_view split);

std::vector<std::string> frame_source_names();

}  // namespace hf::eval
