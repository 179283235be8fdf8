#pragma once
// Ground truth from any hf::FrameSource, chosen by name: the dataset loaders of datasets/
// (open_dataset: icvl, nyu, dexter1, cvar, mshd, image-sequence) and the HDF5 dataset pack
// ("pack"). hf-eval calls this for a --gt that is a dataset root or a pack file; the labels are
// read without the depth images.
#include "datasets/frame.hpp"

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace hf::eval {

struct OpenedGroundTruth {
  std::unique_ptr<FrameSource> source;  // nullptr: no loader of that name is built in
  nlohmann::json config;                // the loader's effective configuration
  std::vector<std::string> notes;       // what the loader adjusted (truncations, skipped lines)
};

// Opens `root` as dataset `dataset`; `split` "" keeps the loader's default. Throws hf::Error when
// the loader exists but fails (missing files, bad labels).
OpenedGroundTruth open_frame_source(std::string_view dataset, const std::filesystem::path& root, std::string_view split);

std::vector<std::string> frame_source_names();

}  // namespace hf::eval
