#pragma once
// CVAR (Oberweger et al., CVPR 2016) on its own layout: <root>/Pk/ for the folders P1..P7 that exist,
// each with NNNNNN_depth.png (16-bit, mm, 32001 = no reading; P1 and P3 are 321 wide with an all-zero
// last column and load as 320) and the annotation files of cvar_labels.hpp. Joints: 21 in MSRA order,
// lifted from (u, v, z) with the Creative Senz3D camera.
//
// Splits: "all" (the whole set as test, the dataset README's first protocol) or, for its second
// protocol (5-fold cross-validation, folds not defined by the release), "test"/"train" of fold k:
// the frames of the selected folders in folder then file order are cut into `fold_count` contiguous
// blocks (block k = frames [k N / F, (k + 1) N / F)); contiguous blocks keep neighbouring, nearly
// identical frames of a sequence on the same side of the split. Subset "reference": the frames of
// subset_files.txt.
#include "datasets/camera.hpp"
#include "datasets/cvar_labels.hpp"
#include "datasets/depth_png.hpp"
#include "datasets/frame.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hf::datasets {

// Folds of the cross-validation: every fold keeps frames to test on up to a thousand folds.
inline constexpr int kMaxCvarFoldCount = 1000;

struct CvarOptions {
  std::vector<std::string> folders;  // empty: every P1..P7 that exists
  std::string split = "all";         // "all", "train", "test"
  int fold = 0;                      // 0-based, with train/test
  int fold_count = 5;
  std::string subset;                // "" or "reference"
  bool labels_only = false;
  Camera camera = cvar_camera();
};

// Annotations of one frame beyond its joints (present when the corresponding file exists).
struct CvarAnnotations {
  bool reference = false;                 // listed in subset_files.txt
  std::vector<int> visible_joints;        // vis.txt (reference frames)
  std::vector<CvarZOrder> z_order;        // pb.txt (reference frames)
  std::optional<std::array<std::uint8_t, 5>> fingertip_visible;  // visible_fingertips.txt, pinky -> thumb
};

class CvarDataset : public FrameSource {
 public:
  CvarDataset(const std::filesystem::path& root, CvarOptions options);

  std::size_t size() const override { return frames_.size(); }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override { return options_.camera; }
  std::string name() const override;

  const std::vector<std::string>& folders() const { return folders_; }
  std::size_t folder_frame_count(const std::string& folder) const;
  const CvarAnnotations& annotations(std::size_t index) const { return frames_.at(index).annotations; }
  const CvarJointLabel& label(std::size_t index) const { return frames_.at(index).label; }
  const std::string& folder(std::size_t index) const { return frames_.at(index).folder; }
  std::filesystem::path image_path(std::size_t index) const;

 private:
  struct Entry {
    std::string folder;
    CvarJointLabel label;
    CvarAnnotations annotations;
  };
  std::filesystem::path root_;
  CvarOptions options_;
  DepthEncoding encoding_;
  std::vector<std::string> folders_;
  std::vector<std::size_t> folder_counts_;
  std::vector<Entry> frames_;
};

}  // namespace hf::datasets
