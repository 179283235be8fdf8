#pragma once
// A depth frame with its camera and annotation, and the interface every loader implements.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/joint_layout.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hf::datasets {

// Per-pixel part labels, row-major, same size as the depth image (values: datasets/hand_parts.hpp).
struct PartLabelImage {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> labels;
  std::uint8_t at(int u, int v) const { return labels[static_cast<std::size_t>(v) * width_px + u]; }
};

struct Frame {
  std::string id;        // stable identifier within its dataset, e.g. "P1/000000" or "test_seq_1/image_0000"
  std::string sequence;  // sequence or folder name
  DepthImage depth;
  Camera camera;
  const JointLayout* layout = nullptr;  // layout of `joints` (the dataset's own)
  JointPositions joints;                // xyz mm, camera frame, y-down unless camera.y_up
  std::optional<PartLabelImage> parts;
};

// A dataset or sequence of frames, loaded lazily by index. Implementations must allow concurrent
// load() calls from several threads.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::size_t size() const = 0;
  virtual Frame load(std::size_t index) const = 0;
  virtual const JointLayout& layout() const = 0;
  virtual Camera camera() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace hf::datasets
