#include "datasets/dexter1_loader.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hf::datasets {

namespace fs = std::filesystem;

const std::vector<std::string>& dexter1_sequence_names() {
  static const std::vector<std::string> names = {"adbadd", "fingercount", "fingerwave", "flexex1",
                                                 "pinch",  "random",      "tigergrasp"};
  return names;
}

namespace {

struct SequenceFiles {
  fs::path pos3d, pos2d, depth_dir;  // empty when absent
};

SequenceFiles locate(const fs::path& root, const std::string& seq) {
  for (const fs::path& base : {root / "data" / seq, root / seq}) {
    if (fs::is_regular_file(base / "annotations" / "Pos3D.txt")) {
      SequenceFiles s{base / "annotations" / "Pos3D.txt", {}, {}};
      if (fs::is_regular_file(base / "annotations" / "Pos2D.txt")) s.pos2d = base / "annotations" / "Pos2D.txt";
      if (fs::is_directory(base / "tof" / "depth")) s.depth_dir = base / "tof" / "depth";
      return s;
    }
  }
  if (fs::is_regular_file(root / "Pos3D" / (seq + ".txt"))) {
    SequenceFiles s{root / "Pos3D" / (seq + ".txt"), {}, {}};
    if (fs::is_regular_file(root / "Pos2D" / (seq + ".txt"))) s.pos2d = root / "Pos2D" / (seq + ".txt");
    return s;
  }
  return {};
}

std::vector<fs::path> sorted_pngs(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

Dexter1Dataset::Dexter1Dataset(const fs::path& root, Dexter1Options options) : options_(std::move(options)) {
  if (!fs::is_directory(root)) throw core::Error(fmt::format("{}: Dexter1 root is not a directory", root.string()));
  encoding_.invalid_raw = {32001};
  encoding_.max_valid_mm = options_.background_mm;
  encoding_.width_px = options_.camera.width_px;
  encoding_.height_px = options_.camera.height_px;
  const std::vector<std::string>& wanted = options_.sequences.empty() ? dexter1_sequence_names() : options_.sequences;
  std::vector<SequenceFiles> files;
  for (const std::string& seq : wanted) {
    SequenceFiles s = locate(root, seq);
    if (s.pos3d.empty()) {
      if (!options_.sequences.empty())
        throw core::Error(fmt::format("{}: Dexter1 sequence '{}' has no Pos3D labels ({}/{}/annotations/Pos3D.txt or {}/Pos3D/{}.txt)",
                                root.string(), seq, root.string(), seq, root.string(), seq));
      continue;
    }
    sequences_.push_back(seq);
    files.push_back(std::move(s));
  }
  if (sequences_.empty()) throw core::Error(fmt::format("{}: no Dexter1 sequence with Pos3D labels", root.string()));
  labels_only_ = options_.labels_only ||
                 std::all_of(files.begin(), files.end(), [](const SequenceFiles& s) { return s.depth_dir.empty(); });

  for (std::size_t s = 0; s < sequences_.size(); ++s) {
    const Dexter1Markers pos3d = read_dexter1_markers(files[s].pos3d, 3);
    std::size_t n = pos3d.frame_count();
    std::vector<fs::path> images;
    if (!labels_only_) {
      if (files[s].depth_dir.empty())
        throw core::Error(fmt::format("{}: sequence '{}' has labels but no tof/depth folder", root.string(), sequences_[s]));
      images = sorted_pngs(files[s].depth_dir);
      if (images.size() != n) {
        notes_.push_back(fmt::format("{}: {} labelled frames but {} depth images; truncated to {}", sequences_[s], n,
                                     images.size(), std::min(n, images.size())));
        n = std::min(n, images.size());
      }
    }
    const double sign = options_.mirror_x ? -1.0 : 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      Entry e;
      e.sequence = s;
      e.index_in_sequence = i;
      e.xyz = pos3d.values[i];
      e.valid = pos3d.valid[i];
      for (int m = 0; m < kDexter1MarkerCount; ++m) e.xyz[3 * m] *= sign;
      if (!labels_only_) e.image = images[i];
      frames_.push_back(std::move(e));
    }
    sequence_counts_.push_back(n);

    if (!files[s].pos2d.empty()) {
      const Dexter1Markers pos2d = read_dexter1_markers(files[s].pos2d, 2);
      Dexter1ProjectionCheck check{sequences_[s], 0, 0, 0};
      const std::size_t m = std::min(pos2d.frame_count(), pos3d.frame_count());
      for (std::size_t i = 0; i < m; ++i)
        for (int k = 0; k < kDexter1MarkerCount; ++k) {
          if (!pos3d.valid[i][k] || !pos2d.valid[i][k] || pos3d.values[i][3 * k + 2] <= 0) continue;
          const Eigen::Vector3d p(sign * pos3d.values[i][3 * k], pos3d.values[i][3 * k + 1], pos3d.values[i][3 * k + 2]);
          const Eigen::Vector2d uv(pos2d.values[i][2 * k], pos2d.values[i][2 * k + 1]);
          const Eigen::Vector3d a = options_.camera.xyz_to_uvd(p);
          const Eigen::Vector3d b = options_.camera.xyz_to_uvd(Eigen::Vector3d(-p.x(), p.y(), p.z()));
          check.mean_error_px += (a.head<2>() - uv).norm();
          check.mean_error_other_px += (b.head<2>() - uv).norm();
          ++check.markers_compared;
        }
      if (check.markers_compared > 0) {
        check.mean_error_px /= static_cast<double>(check.markers_compared);
        check.mean_error_other_px /= static_cast<double>(check.markers_compared);
      }
      if (pos2d.frame_count() != pos3d.frame_count())
        notes_.push_back(fmt::format("{}: Pos2D has {} frames, Pos3D {}", sequences_[s], pos2d.frame_count(),
                                     pos3d.frame_count()));
      if (check.markers_compared > 0 && !check.mirroring_confirmed())
        notes_.push_back(fmt::format("{}: Pos3D projects onto Pos2D better with the opposite x convention ({:.2f} px vs "
                                     "{:.2f} px): check mirror_x",
                                     sequences_[s], check.mean_error_other_px, check.mean_error_px));
      projection_checks_.push_back(check);
    }
  }
}

const JointLayout& Dexter1Dataset::layout() const { return benchmark_joints("dexter1").layout; }

std::size_t Dexter1Dataset::sequence_frame_count(const std::string& sequence) const {
  const auto it = std::find(sequences_.begin(), sequences_.end(), sequence);
  return it == sequences_.end() ? 0 : sequence_counts_[it - sequences_.begin()];
}

std::size_t Dexter1Dataset::missing_marker_count() const {
  std::size_t n = 0;
  for (const Entry& e : frames_) n += static_cast<std::size_t>(std::count(e.valid.begin(), e.valid.end(), std::uint8_t{0}));
  return n;
}

Frame Dexter1Dataset::load(std::size_t index) const {
  if (index >= frames_.size()) throw core::Error(fmt::format("Dexter1 frame {} out of range ({} frames)", index, frames_.size()));
  const Entry& e = frames_[index];
  Frame f;
  f.sequence = sequences_[e.sequence];
  f.id = fmt::format("{}/{:05d}", f.sequence, e.index_in_sequence);
  f.camera = options_.camera;
  f.layout = &layout();
  f.joints = JointPositions(kDexter1MarkerCount);
  for (int m = 0; m < kDexter1MarkerCount; ++m)
    if (e.valid[m]) f.joints.set(m, Eigen::Vector3d(e.xyz[3 * m], e.xyz[3 * m + 1], e.xyz[3 * m + 2]));
  if (!labels_only_) f.depth = read_depth_png(e.image, encoding_);
  return f;
}

}  // namespace hf::datasets
