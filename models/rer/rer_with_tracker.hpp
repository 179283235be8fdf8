#pragma once
// An RER model together with the CDO tracker it was trained with, loaded and checked: the tracker
// file (the model's own path, or `tracker_override` when the file has moved) must have the content
// fingerprint the RER model recorded, and so must the forest the tracker names; a tracker whose
// bytes differ would give estimates the cascade never learned to correct.
#include "models/cdo/cdo_tracker_file.hpp"
#include "models/rer/perturbed_samples.hpp"
#include "models/rer/rer_model.hpp"

#include <filesystem>

namespace hf::rer {

struct RerWithTracker {
  RerModel rer;
  std::filesystem::path tracker_path;
  cdo::CdoTrackerModel tracker;
  TrackerParts parts;  // the forest, the bundled hand, the tracker's settings
};

// Throws hf::core::Error naming the files for a fingerprint that differs, or any reader's error.
RerWithTracker load_rer_with_tracker(const std::filesystem::path& rer_model, const std::filesystem::path& tracker_override = {});

}  // namespace hf::rer
