#pragma once
// One entry point for every dataset: open_dataset(name, root, options) gives a FrameSource over the
// dataset's own on-disk layout (icvl, nyu, dexter1, cvar, mshd / image-sequence) or over a
// handforge HDF5 pack ("pack", root = the .h5 file; synthetic sets and converted benchmarks alike),
// with the effective configuration (for provenance) and the loader's notes (truncations, skipped
// lines) that a command should show. One table holds every name with what a command needs to know
// about the dataset before opening it (dataset_entry).
#include "datasets/camera.hpp"
#include "datasets/cvar_loader.hpp"
#include "datasets/dexter1_loader.hpp"
#include "datasets/frame.hpp"
#include "datasets/icvl_loader.hpp"
#include "datasets/image_sequence_loader.hpp"
#include "datasets/nyu_loader.hpp"

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

struct DatasetOptions {
  // Common to all datasets; "" / empty keeps each loader's default.
  std::string split;                   // icvl, nyu: train | test; cvar: all | train | test
  std::string subset;                  // icvl: original | rotated | test_seq_1 | test_seq_2; nyu: subject1 | subject2; cvar: reference
  std::vector<std::string> sequences;  // cvar folders, dexter1 / image-sequence sequences
  bool labels_only = false;            // read the labels without requiring depth images
  std::optional<Camera> camera;        // replaces the dataset's camera
  // Dataset-specific settings (split, subset, sequences, labels_only and camera above override theirs).
  IcvlOptions icvl;
  NyuOptions nyu;
  CvarOptions cvar;
  Dexter1Options dexter1;
  ImageSequenceOptions image_sequence = mshd_preset();
};

struct OpenedDataset {
  std::unique_ptr<FrameSource> source;
  nlohmann::json config;           // effective configuration: dataset, root and every setting used
  std::vector<std::string> notes;  // what the loader had to adjust, one line each
};

struct DatasetEntry {
  std::string name;
  std::optional<Camera> camera;  // the loader's default camera; none for a pack (its camera is in the file)
  // Joint set of the dataset's community-format label and prediction files (NYU's hold the 14
  // evaluation joints, ICVL's all 16, CVAR's 21 in MSRA order, Dexter1's 6, MSHD's 21 in the
  // canonical order; the synthetic protocol's packs are scored on the 21 canonical joints); "" when
  // it has none.
  std::string label_joint_set;
};

std::vector<std::string> dataset_names();  // icvl, nyu, dexter1, cvar, mshd, image-sequence, pack, synthetic
// Throws hf::core::Error for an unknown name, naming the known ones.
const DatasetEntry& dataset_entry(std::string_view name);
// Throws hf::core::Error for an unknown name or a dataset that cannot be opened.
OpenedDataset open_dataset(std::string_view name, const std::filesystem::path& root, const DatasetOptions& options = {});

}  // namespace hf::datasets
