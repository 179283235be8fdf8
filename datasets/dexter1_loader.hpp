#pragma once
// Dexter 1 (Sridhar et al., ICCV 2013): seven tracking sequences, no train/test split. Layouts read:
//   release:  <root>[/data]/<seq>/tof/depth/*.png (16-bit mm, listed in sorted order; file names are
//             unverified) with <root>[/data]/<seq>/annotations/Pos3D.txt and, when present, Pos2D.txt
//   labels-only mirror: <root>/Pos3D/<seq>.txt (and <root>/Pos2D/<seq>.txt)
// Joints: the five fingertips and the palm centre (layout "dexter1"); missing markers are invalid.
// Pos3D's x axis is mirrored relative to an x-right pinhole on the stored image, so x is negated on
// load (`mirror_x`); with Pos2D present the choice is verified by projecting Pos3D through the camera.
// Depth at or beyond `background_mm` (public readers use 6000; the exact sentinel is unverified,
// 32001 is the Creative SDK value) is no reading. Label files longer than the image list are cut to
// the shorter, and the cut is reported in notes().
#include "datasets/camera.hpp"
#include "datasets/depth_png.hpp"
#include "datasets/dexter1_labels.hpp"
#include "datasets/frame.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets {

const std::vector<std::string>& dexter1_sequence_names();  // adbadd ... tigergrasp

struct Dexter1Options {
  std::vector<std::string> sequences;  // empty: each of the seven that exists
  bool mirror_x = true;
  double background_mm = 6000.0;
  bool labels_only = false;  // the mirror layout has no depth: implied when no tof/depth folder exists
  Camera camera = dexter1_camera();
};

// Pos3D projected through the camera against Pos2D, for one sequence.
struct Dexter1ProjectionCheck {
  std::string sequence;
  std::size_t markers_compared = 0;
  double mean_error_px = 0;          // with x as loaded
  double mean_error_other_px = 0;    // with the opposite x convention
  bool mirroring_confirmed() const { return markers_compared > 0 && mean_error_px < mean_error_other_px; }
};

class Dexter1Dataset : public FrameSource {
 public:
  Dexter1Dataset(const std::filesystem::path& root, Dexter1Options options);

  std::size_t size() const override { return frames_.size(); }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override { return options_.camera; }
  std::string name() const override { return "dexter1"; }

  const std::vector<std::string>& sequences() const { return sequences_; }
  std::size_t sequence_frame_count(const std::string& sequence) const;
  std::size_t missing_marker_count() const;
  const std::vector<Dexter1ProjectionCheck>& projection_checks() const { return projection_checks_; }
  const std::vector<std::string>& notes() const { return notes_; }
  bool labels_only() const { return labels_only_; }

 private:
  struct Entry {
    std::size_t sequence = 0;
    std::size_t index_in_sequence = 0;
    std::array<double, 18> xyz{};
    std::array<std::uint8_t, 6> valid{};
    std::filesystem::path image;
  };
  Dexter1Options options_;
  DepthEncoding encoding_;
  bool labels_only_ = false;
  std::vector<std::string> sequences_;
  std::vector<std::size_t> sequence_counts_;
  std::vector<Entry> frames_;
  std::vector<Dexter1ProjectionCheck> projection_checks_;
  std::vector<std::string> notes_;
};

}  // namespace hf::datasets
