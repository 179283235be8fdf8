#include "models/rer/rer_with_tracker.hpp"

#include "datasets/core/error.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/hand/hand_rig.hpp"
#include "models/rer/file_fingerprint.hpp"
#include "models/rer/rer_model_file.hpp"

#include <fmt/format.h>

namespace hf::rer {

RerWithTracker load_rer_with_tracker(const std::filesystem::path& rer_model, const std::filesystem::path& tracker_override) {
  RerWithTracker out;
  out.rer = load_rer_model(rer_model);
  out.tracker_path = tracker_override.empty() ? out.rer.tracker.tracker_model : tracker_override;
  if (!std::filesystem::is_regular_file(out.tracker_path))
    throw core::Error(fmt::format("{}: its CDO tracker '{}' is not a file", rer_model.string(), out.tracker_path.string()));
  const std::string tracker_print = file_fingerprint_fnv1a(out.tracker_path);
  if (tracker_print != out.rer.tracker.tracker_fnv1a)
    throw core::Error(fmt::format("{}: was trained with a CDO tracker of fingerprint {}, but '{}' has {}", rer_model.string(),
                                  out.rer.tracker.tracker_fnv1a, out.tracker_path.string(), tracker_print));
  out.tracker = cdo::load_cdo_tracker(out.tracker_path);
  const std::string forest_print = file_fingerprint_fnv1a(out.tracker.forest_model);
  if (forest_print != out.rer.tracker.forest_fnv1a)
    throw core::Error(fmt::format("{}: was trained with a forest of fingerprint {}, but the tracker's forest '{}' has {}", rer_model.string(),
                                  out.rer.tracker.forest_fnv1a, out.tracker.forest_model.string(), forest_print));
  out.parts.forest = std::make_shared<const forest::HandPartForest>(forest::load_hand_part_forest(out.tracker.forest_model));
  out.parts.kinematics = std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
  out.parts.settings = out.tracker.settings;
  return out;
}

}  // namespace hf::rer
