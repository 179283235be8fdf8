#pragma once
// Synthetic depth frames: sample a pose, skin the hand and refit its BVH, render depth and part
// labels, add the optional scene, apply the sensor noise. Frame i draws all its randomness from
// FrameRandomStream(seed, i), so a set is the same whatever the number of threads and whichever frames are
// generated first.
#include "datasets/core/progress.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/frame.hpp"
#include "labeling/depth_noise.hpp"
#include "labeling/hand_renderer.hpp"
#include "labeling/pose_sampler.hpp"
#include "labeling/pose_sequence.hpp"
#include "labeling/scene_geometry.hpp"
#include "models/hand/joint_limits.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::labeling {

struct SynthSettings {
  std::string camera = "icvl";  // a camera preset (datasets/camera.hpp)
  std::size_t frames = 1000;
  std::uint64_t seed = 1;
  bool forearm = true;          // render the generated forearm
  PoseSamplerSettings sampler;
  SequenceSettings sequence;   // frames_per_sequence 0: independent frames (pose_sequence.hpp)
  DepthNoiseSettings noise;     // noise.model "" picks the camera's sensor (default_noise_model)
  SceneSettings scene;
  PacketWidth packet_width = PacketWidth::k16;
  std::size_t batch_frames = 64;  // frames generated in parallel before they are written in order
  // How the pack's image chunks are coded (datasets/dataset_pack.hpp; both stock shuffle + deflate).
  datasets::ChunkEncoder pack_encoder = datasets::ChunkEncoder::kRunLength;

  SynthSettings() { noise.model.clear(); }
  // The effective configuration, as recorded in every output.
  nlohmann::json to_json() const;
  void validate() const;
};

struct SyntheticFrame {
  datasets::Frame frame;  // canonical-layout joints, depth with noise, parts
  hand::HandPose pose;
  std::size_t rays_cast = 0;
};

class SyntheticFrameGenerator {
 public:
  explicit SyntheticFrameGenerator(SynthSettings settings);
  const SynthSettings& settings() const { return settings_; }
  const datasets::Camera& camera() const { return camera_; }
  // How generate() renders (benchmarks time the same render on its own).
  RenderSettings render_settings() const;
  const DepthNoiseSettings& noise() const { return noise_; }
  std::shared_ptr<const hand::HandKinematics> kinematics() const { return kinematics_; }
  std::unique_ptr<HandRenderer> make_renderer() const;
  // Frame `index` rendered with `renderer` (one per thread).
  SyntheticFrame generate(std::size_t index, HandRenderer& renderer) const;
  // Generates frames [0, frames) in parallel batches and hands them to `sink` in index order.
  void generate_all(const std::function<void(SyntheticFrame&&)>& sink, core::Progress* progress = nullptr) const;
  // The same, with `prepare` run on each frame in the worker thread that made it, before the sink
  // sees the frame (e.g. compressing it while it is in that core's cache).
  void generate_all(const std::function<void(SyntheticFrame&&)>& sink, core::Progress* progress,
                    const std::function<void(std::size_t index, SyntheticFrame& frame)>& prepare) const;

 private:
  SynthSettings settings_;
  datasets::Camera camera_;
  DepthNoiseSettings noise_;
  DepthNoiseModel noise_model_;  // noise_ prepared for camera_ (per-pixel unit rays computed once)
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  std::unique_ptr<PoseSampler> sampler_;
  std::unique_ptr<PoseSequencer> sequencer_;  // set when settings_.sequence is enabled
};

// Writes the whole synthetic set as a dataset pack (datasets/dataset_pack.hpp): joint_layout
// "canonical", part labels, pose parameters (labeling/pose_params.hpp), provenance with the
// effective configuration. Returns the number of rays cast.
std::size_t write_synthetic_pack(const SynthSettings& settings, const std::filesystem::path& out, const std::string& tool,
                                 core::Progress* progress = nullptr);

}  // namespace hf::labeling
