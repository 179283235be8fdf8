#include "eval/method_spec.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/core/error.hpp"
#include "datasets/ground_truth.hpp"
#include "datasets/hdf5_signature.hpp"
#include "eval/prediction_file.hpp"

#include <fmt/format.h>

namespace hf::eval {

MethodSpec parse_method_spec(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size())
    throw core::Error(fmt::format("--pred '{}': expected NAME=FILE or NAME=FILE@BEGIN:END", text));
  MethodSpec spec;
  spec.name = std::string(text.substr(0, eq));
  std::string_view file = text.substr(eq + 1);
  const auto at = file.rfind('@');
  if (at != std::string_view::npos && file.substr(at + 1).find(':') != std::string_view::npos) {
    spec.frames = parse_frame_range(file.substr(at + 1), fmt::format("--pred {}", spec.name));
    file = file.substr(0, at);
  }
  spec.file = std::string(file);
  return spec;
}

datasets::PoseSet load_method_predictions(const MethodSpec& spec, const datasets::Camera& camera, const std::string& default_joint_set,
                                const std::string& target_joint_set) {
  if (!std::filesystem::exists(spec.file))
    throw core::Error(fmt::format("{}: no such prediction file (method '{}')", spec.file.string(), spec.name));
  datasets::PoseSet poses;
  if (datasets::is_hdf5_file(spec.file)) {
    PredictionFile pf = read_predictions(spec.file);
    poses = std::move(pf.poses);
    // Errors are invariant to a consistent axis flip, not to a mixed one: bring y to the ground
    // truth camera's convention.
    if (pf.camera.y_up != camera.y_up)
      for (std::size_t k = 1; k < poses.xyz_mm.size(); k += 3) poses.xyz_mm[k] = -poses.xyz_mm[k];
  } else {
    const std::string set = spec.joint_set.empty() ? default_joint_set : spec.joint_set;
    const int joints = datasets::benchmark_joints(set).layout.size();
    const datasets::TextJointFormat format =
        spec.text_format.empty() ? datasets::TextJointFormat::kUvd : datasets::text_joint_format(spec.text_format);
    const datasets::UvdTable table = datasets::read_uvd_file(spec.file, joints, format);
    if (format == datasets::TextJointFormat::kXyz) {
      poses = datasets::pose_set_from_xyz(table, set, spec.name);
    } else {
      const double outside = datasets::fraction_outside_image(table, camera);
      if (spec.text_format.empty() && outside > kMaxUvdOutsideFraction)
        throw core::Error(fmt::format(
            "{}: {:.1f} % of the joints read as uvd fall outside the {} image ({} x {} px), so the values do not look like u, v in "
            "pixels; if they are camera-frame xyz in mm give --pred-format {}=xyz (or {}=uvd to score them as uvd anyway)",
            spec.file.string(), 100 * outside, camera.name, camera.width_px, camera.height_px, spec.name, spec.name));
      poses = datasets::pose_set_from_uvd(table, camera, set, spec.name, false);
    }
  }
  try {
    return datasets::to_joint_set(poses, target_joint_set);
  } catch (const core::Error& e) {
    throw core::Error(fmt::format("{}: {}", spec.file.string(), e.what()));
  }
}

}  // namespace hf::eval
