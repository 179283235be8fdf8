#pragma once
// The HDF5 dataset pack: the one on-disk format that hf-label synth writes, hf-data convert writes
// from any loader, and every trainer reads. Schema (format "handforge-pack", version 2):
//
//   /                      attributes: format, format_version, joint_layout (benchmark joint-set
//                          name), camera_name, camera_fx_px, camera_fy_px, camera_cx_px, camera_cy_px,
//                          camera_width_px, camera_height_px, camera_y_up, frame_count, and the
//                          provenance (tool, version, git_revision, seed, config as JSON text)
//   /depth_mm              uint16 [N, H, W]; 0 = invalid; chunk [1, H, W], shuffle + deflate
//                          (the writer's chunk_encoder chooses how the deflate stream is made)
//   /parts                 uint8  [N, H, W] (optional); values of datasets/hand_parts.hpp
//   /joints_xyz_mm         float32 [N, J, 3] in the pack's joint layout, camera frame
//   /joints_uvd            float32 [N, J, 3] (u px, v px, d mm) through the pack's camera
//   /joints_valid          uint8  [N, J]
//   /canonical_xyz_mm      float32 [N, 21, 3] the same joints mapped to the canonical layout, for
//   /canonical_valid       uint8  [N, 21]      readers without the mappings (handforge maps a
//                                             loaded frame: canonical_joints, benchmark_layouts.hpp)
//   /pose                  float32 [N, P] (optional); attribute `names` = JSON list of P names
//   /frame_id, /sequence   string [N], fixed-length UTF-8, null-padded, deflated (version 1: uint8
//                          bytes joined by '\n')
//   /joint_names           string [J]: joint_layout's joint names in order (version 2)
//
// Writing streams frame by frame (memory bounded by one chunk) into `<out>.tmp`, renamed on commit().
// Reading is lazy: frames are read on demand; load() may be called from several threads.
#include "datasets/core/provenance.hpp"
#include "datasets/frame.hpp"

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace hf::datasets {

inline constexpr const char* kPackFormat = "handforge-pack";
// Version 2: frame_id, sequence and joint_names are HDF5 string arrays (version 1 joined the names
// by newlines in uint8 datasets and had no joint_names; it is still read).
inline constexpr int kPackFormatVersion = 2;

// How the writer codes the image chunks. Both write stock shuffle + deflate chunks (HDF5's own
// filters, h5py and every reader of the repo read either); they differ in speed and size
// (labeling/README.md): run-length codes runs of equal bytes and entropy-codes the rest
// (datasets/run_length_deflate.hpp), libdeflate searches for matches at level 4.
enum class ChunkEncoder { kRunLength, kLibdeflate };
ChunkEncoder chunk_encoder_from_name(const std::string& name);  // "run-length" | "libdeflate"
const char* chunk_encoder_name(ChunkEncoder e);

struct PackHeader {
  Camera camera;
  std::string joint_layout;                   // name understood by benchmark_joints()
  std::vector<std::string> pose_param_names;  // empty: no /pose dataset
  bool with_parts = false;
  core::Provenance provenance;
  ChunkEncoder chunk_encoder = ChunkEncoder::kRunLength;  // writing only: not stored in the file
};

// Everything append() stores for one frame, prepared (checked, compressed) without touching the file.
struct EncodedFrame {
  std::vector<std::uint8_t> depth_chunk, parts_chunk, valid, canon_valid;
  std::vector<float> xyz, uvd, cxyz, pose;
  std::string id, sequence;
};

class DatasetPackWriter {
 public:
  DatasetPackWriter(const std::filesystem::path& path, PackHeader header);
  ~DatasetPackWriter();  // without commit() the temporary file is removed
  DatasetPackWriter(const DatasetPackWriter&) = delete;
  DatasetPackWriter& operator=(const DatasetPackWriter&) = delete;

  // frame.depth must match the camera size; frame.joints the pack layout; frame.parts is required
  // when with_parts. pose_params must have pose_param_names.size() values (or be empty when none).
  void append(const Frame& frame, std::span<const double> pose_params = {});
  // Appends frames in order; compressing their images runs in parallel (OpenMP), so a producer
  // that makes frames in batches is not held up by a serial writer. pose_params: empty, or one
  // vector per frame.
  void append_batch(std::span<const Frame* const> frames, std::span<const std::vector<double>> pose_params = {});
  // append() in two steps, for a producer that compresses each frame in the thread that made it
  // (while its images are still in that core's cache): encode() checks and compresses a frame and
  // may run on several threads at once; append_encoded() stores encoded frames in order.
  EncodedFrame encode(const Frame& frame, std::span<const double> pose_params = {}) const;
  void append_encoded(EncodedFrame& encoded);
  std::size_t size() const;
  void commit();

 private:
  struct Impl;
  void write(EncodedFrame& encoded);
  std::unique_ptr<Impl> impl_;
};

class DatasetPack : public FrameSource {
 public:
  explicit DatasetPack(const std::filesystem::path& path);  // throws hf::core::Error on a bad file
  ~DatasetPack() override;

  std::size_t size() const override;
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override;
  std::string name() const override;

  const PackHeader& header() const;
  bool has_parts() const;
  // Pose parameters of frame `index` (empty when the pack has none).
  std::vector<double> pose(std::size_t index) const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::datasets
