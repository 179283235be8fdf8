#include "labeling/icvl_export.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/dataset_registry.hpp"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

namespace hf::labeling {

std::size_t write_icvl_dataset(const datasets::FrameSource& source, const std::filesystem::path& root,
                               const IcvlExportSettings& s, core::Progress* progress) {
  const std::filesystem::path sequence = core::checked_relative_name("sequence", s.sequence);
  std::filesystem::path tmp = root;
  tmp += ".tmp";
  std::error_code ec;
  if (std::filesystem::exists(root, ec) && !std::filesystem::is_directory(root, ec))
    throw core::Error(fmt::format("{}: exists and is not a folder (it is never replaced by one)", root.string()));
  std::filesystem::remove_all(tmp, ec);
  // A failure on the way leaves neither the half-written folder nor a changed output.
  struct RemoveOnFailure {
    const std::filesystem::path& tmp;
    bool done = false;
    ~RemoveOnFailure() {
      std::error_code e;
      if (!done) std::filesystem::remove_all(tmp, e);
    }
  } cleanup{tmp};
  const std::filesystem::path depth_dir = tmp / "Training" / "Depth" / sequence;
  std::filesystem::create_directories(depth_dir, ec);
  if (ec) throw core::Error(fmt::format("{}: cannot create ({})", depth_dir.string(), ec.message()));
  const datasets::JointMapping& to_icvl = datasets::benchmark_joints("icvl").from_canonical;
  std::string labels;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const datasets::Frame f = source.load(i);
    const std::string name = fmt::format("image_{:04d}.png", i);
    const std::vector<std::uint16_t> raw = f.depth.to_raw_mm(s.invalid_raw);
    const cv::Mat img(f.depth.height(), f.depth.width(), CV_16UC1, const_cast<std::uint16_t*>(raw.data()));
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", img, png)) throw core::Error(fmt::format("{}: PNG encoding failed", (depth_dir / name).string()));
    core::write_file_atomically(depth_dir / name, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    const datasets::JointPositions icvl = to_icvl.apply(datasets::canonical_joints(f));
    labels += s.sequence + "/" + name;
    for (int j = 0; j < icvl.size(); ++j) {
      if (!icvl.valid[j]) throw core::Error(fmt::format("frame '{}': ICVL joint {} has no valid source joints", f.id, j));
      const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(Eigen::Vector3d(icvl.xyz_mm.col(j)));
      labels += fmt::format(" {:.4f} {:.4f} {:.4f}", uvd.x(), uvd.y(), uvd.z());
    }
    labels += "\n";
    if (progress) progress->tick();
  }
  core::write_file_atomically(tmp / "Training" / "labels.txt", labels);
  std::filesystem::remove_all(root, ec);
  std::filesystem::rename(tmp, root, ec);
  if (ec) throw core::Error(fmt::format("{}: cannot rename from {} ({})", root.string(), tmp.string(), ec.message()));
  cleanup.done = true;
  return source.size();
}

}  // namespace hf::labeling
