#include "labeling/synthetic_frames.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/random_stream.hpp"
#include "datasets/dataset_pack.hpp"
#include "labeling/pose_params.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace hf::labeling {

namespace {
// Separate streams of one frame's generator: the sampler's draws never shift the noise's.
constexpr std::uint64_t kPoseStream = 0, kSceneStream = 1, kNoiseStream = 2;
std::uint64_t stream_of(std::size_t index, std::uint64_t part) { return 4 * static_cast<std::uint64_t>(index) + part; }
}  // namespace

nlohmann::json SynthSettings::to_json() const {
  nlohmann::json j = {{"camera", camera},   {"frames", frames},       {"seed", seed},
          {"forearm", forearm}, {"sampler", sampler.to_json()}, {"noise", noise.to_json()},
          {"scene", scene.to_json()}, {"packet_width", static_cast<int>(packet_width)},
          {"pack_encoder", datasets::chunk_encoder_name(pack_encoder)}};
  // Independent frames record no sequence settings, so their packs stay the bytes they always were.
  if (sequence.enabled()) j["sequence"] = sequence.to_json();
  return j;
}

void SynthSettings::validate() const {
  datasets::camera_preset(camera);
  if (frames == 0) throw core::Error("synth: frames must be > 0");
  if (batch_frames == 0) throw core::Error("synth: batch_frames must be > 0");
  sampler.validate();
  sequence.validate();
  if (!noise.model.empty()) noise.validate();
  scene.validate();
}

SyntheticFrameGenerator::SyntheticFrameGenerator(SynthSettings settings) : settings_(std::move(settings)) {
  settings_.validate();
  camera_ = datasets::camera_preset(settings_.camera);
  if (settings_.noise.model.empty()) {
    // The camera's own sensor model, keeping any explicitly given settings other than the model.
    const DepthNoiseSettings preset = DepthNoiseSettings::preset(default_noise_model(camera_));
    noise_ = preset;
    settings_.noise = preset;
  } else {
    noise_ = settings_.noise;
  }
  noise_model_ = DepthNoiseModel(noise_, camera_);
  hand::RigLoadOptions rig_options;
  rig_options.add_forearm = settings_.forearm;
  kinematics_ = std::make_shared<hand::HandKinematics>(std::make_shared<hand::HandRig>(hand::load_default_hand_rig(hand::Handedness::kRight, rig_options)));
  sampler_ = std::make_unique<PoseSampler>(kinematics_, hand::JointLimits::anatomical(), settings_.sampler, camera_);
  if (settings_.sequence.enabled())
    sequencer_ = std::make_unique<PoseSequencer>(kinematics_, hand::JointLimits::anatomical(), *sampler_, settings_.sequence, camera_);
}

std::unique_ptr<HandRenderer> SyntheticFrameGenerator::make_renderer() const { return std::make_unique<HandRenderer>(kinematics_); }

RenderSettings SyntheticFrameGenerator::render_settings() const {
  RenderSettings rs;
  rs.packet_width = settings_.packet_width;
  return rs;  // no normals: the noise takes the surface's orientation from the depth itself
}

SyntheticFrame SyntheticFrameGenerator::generate(std::size_t index, HandRenderer& renderer) const {
  core::FrameRandomStream pose_rng(settings_.seed, stream_of(index, kPoseStream));
  SyntheticFrame out;
  out.pose = sequencer_ ? sequencer_->pose(settings_.seed, index) : sampler_->sample(pose_rng);
  renderer.set_pose(out.pose);
  RenderedFrame r = renderer.render(camera_, render_settings());
  core::FrameRandomStream scene_rng(settings_.seed, stream_of(index, kSceneStream));
  add_scene_geometry(settings_.scene, camera_, renderer, scene_rng, r);
  core::FrameRandomStream noise_rng(settings_.seed, stream_of(index, kNoiseStream));
  noise_model_.apply(noise_rng, r.depth, &r.parts);
  datasets::Frame& f = out.frame;
  if (sequencer_) {
    const SequencePosition at = sequence_position(settings_.sequence, index);
    f.sequence = sequence_name(at.sequence);
    f.id = fmt::format("{}/{:05d}", f.sequence, at.frame);
  } else {
    f.id = fmt::format("synth/{:07d}", index);
    f.sequence = "synth";
  }
  f.depth = std::move(r.depth);
  f.camera = camera_;
  f.layout = &datasets::canonical_layout();
  f.joints = hand::HandKinematics::canonical_joints(renderer.joint_transforms());
  f.parts = std::move(r.parts);
  out.rays_cast = r.rays_cast;
  return out;
}

void SyntheticFrameGenerator::generate_all(const std::function<void(SyntheticFrame&&)>& sink, core::Progress* progress) const {
  generate_all(sink, progress, {});
}

void SyntheticFrameGenerator::generate_all(const std::function<void(SyntheticFrame&&)>& sink, core::Progress* progress,
                                           const std::function<void(std::size_t, SyntheticFrame&)>& prepare) const {
  const int threads = omp_get_max_threads();
  std::vector<std::unique_ptr<HandRenderer>> renderers(static_cast<std::size_t>(threads));
  for (auto& r : renderers) r = make_renderer();
  const std::size_t n = settings_.frames, batch = settings_.batch_frames;
  std::vector<SyntheticFrame> frames(batch);
  for (std::size_t first = 0; first < n; first += batch) {
    const std::size_t count = std::min(batch, n - first);
    core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t i = 0; i < count; ++i) {
      // The thread number picks scratch only (a renderer); the frame's content depends on its index.
      failures.run(i, [&] {
        frames[i] = generate(first + i, *renderers[static_cast<std::size_t>(omp_get_thread_num())]);
        if (prepare) prepare(first + i, frames[i]);
      });
      if (progress) progress->tick();
    }
    failures.rethrow();
    for (std::size_t i = 0; i < count; ++i) sink(std::move(frames[i]));
  }
}

std::size_t write_synthetic_pack(const SynthSettings& settings, const std::filesystem::path& out, const std::string& tool,
                                 core::Progress* progress) {
  const SyntheticFrameGenerator gen(settings);
  datasets::PackHeader header;
  header.camera = gen.camera();
  header.joint_layout = "canonical";
  header.pose_param_names = pose_param_names();
  header.with_parts = true;
  header.provenance.tool = tool;
  header.provenance.seed = settings.seed;
  header.provenance.config = gen.settings().to_json();
  header.chunk_encoder = settings.pack_encoder;
  datasets::DatasetPackWriter writer(out, header);
  std::size_t rays = 0;
  // Each frame is compressed in the thread that rendered it, while its images are in that core's
  // cache; the sink stores the compressed frames in order, a batch at a time.
  const std::size_t batch = std::max<std::size_t>(1, settings.batch_frames);
  std::vector<datasets::EncodedFrame> encoded(batch);
  gen.generate_all(
      [&](SyntheticFrame&& f) {
        rays += f.rays_cast;
        writer.append_encoded(encoded[writer.size() % batch]);
      },
      progress,
      [&](std::size_t index, SyntheticFrame& f) { encoded[index % batch] = writer.encode(f.frame, pose_params(f.pose)); });
  writer.commit();
  return rays;
}

}  // namespace hf::labeling
