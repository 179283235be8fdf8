#pragma once
// Model files and packs the prediction tests write themselves: a small hand-part forest trained on
// the forest tests' toy pack (tests/models/forest/toy_hand_pack.hpp), a blob classifier trained on
// made-up ray features, and a pack of blank frames in given sequences.
#include <filesystem>
#include <string>
#include <vector>

namespace hf::eval::testing {

// Trains on a toy pack of 6 frames (posterior filter on: radius 10 mm) and saves the model file.
void write_toy_forest(const std::filesystem::path& model);
// A classifier of the estimator's default ray count and step, saved as a model file.
void write_toy_blob_classifier(const std::filesystem::path& model);
// Frame i is blank (no valid depth), id "f<i>", in sequence sequences[i]; ICVL camera and layout.
void write_sequence_pack(const std::filesystem::path& path, const std::vector<std::string>& sequences);

}  // namespace hf::eval::testing
