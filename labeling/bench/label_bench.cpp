#include "labeling/bench/label_bench.hpp"

#include "datasets/core/bench_clock.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"
#include "labeling/relabel.hpp"

#include <chrono>
#include <cstdlib>
#include <tuple>
#include <ctime>
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

namespace hf::labeling {

namespace {
using core::bench::seconds_since;
using core::bench::thread_cpu_seconds;

// 2. Synthetic frames, the whole pipeline except file writing, on all threads (one renderer per
// thread, frames in parallel, as generate_all does).
nlohmann::json measure_synthetic(const SyntheticFrameGenerator& gen, const LabelBenchSettings& s, int threads) {
  const SynthSettings& synth = gen.settings();
  std::vector<std::unique_ptr<HandRenderer>> renderers(static_cast<std::size_t>(threads));
  for (auto& r : renderers) r = gen.make_renderer();
  std::size_t rays = 0, hand_pixels = 0;
  double cpu = 0;
  const auto t0 = std::chrono::steady_clock::now();
  core::ParallelFailures failures;
#pragma omp parallel reduction(+ : rays, hand_pixels, cpu)
  {
    const double c0 = thread_cpu_seconds();
#pragma omp for schedule(dynamic, 8) nowait
    for (std::size_t i = 0; i < s.synth_frames; ++i)
      failures.run(i, [&] {
        const SyntheticFrame f = gen.generate(i, *renderers[static_cast<std::size_t>(omp_get_thread_num())]);
        rays += f.rays_cast;
        for (std::uint8_t l : f.frame.parts->labels) hand_pixels += l < datasets::kLabelledPartCount;
      });
    cpu += thread_cpu_seconds() - c0;
  }
  failures.rethrow();
  const double t = seconds_since(t0);
  // Where one frame's time goes, measured on one thread (as inside generate_all, where each
  // thread renders its own frames serially) over the first frames, in thread CPU time: the whole
  // generate(), posing alone (forward kinematics, skinning, BVH refit) and render() alone (ray
  // culling, packet set-up and Embree traversal) with the default 4x4-block culling and with the
  // per-pixel coverage test, on the same poses. The remainder of generate() is pose sampling, scene geometry and noise.
  const std::size_t probe = std::min<std::size_t>(s.synth_frames, 400);
  HandRenderer& r0 = *renderers[0];
  double t_generate = 0, t_pose = 0, t_render = 0, t_render_pixels = 0, t_traversal = 0;
  std::size_t rays_pixels = 0;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  {
    const RenderSettings rs = gen.render_settings();
    RenderSettings pixels = rs;
    pixels.pixel_coverage = true;
    // Interleaved per frame, so that a change in the machine's load affects every figure alike.
    for (std::size_t i = 0; i < probe; ++i) {
      const double g0 = thread_cpu_seconds();
      const SyntheticFrame f = gen.generate(i, r0);
      const double p0 = thread_cpu_seconds();
      r0.set_pose(f.pose);
      const double r1 = thread_cpu_seconds();
      r0.render(gen.camera(), rs);
      const double r2 = thread_cpu_seconds();
      rays_pixels += r0.render(gen.camera(), pixels).rays_cast;
      t_render_pixels += thread_cpu_seconds() - r2;
      // Embree's own time: the frame's packets, set up beforehand, traced again back to back.
      std::vector<RayPacket> packets = r0.ray_packets(gen.camera(), rs);
      const double e0 = thread_cpu_seconds();
      for (RayPacket& p : packets) r0.trace(p, rs.packet_width);
      t_traversal += thread_cpu_seconds() - e0;
      t_generate += p0 - g0;
      t_pose += r1 - p0;
      t_render += r2 - r1;
    }
  }
  omp_set_num_threads(saved);
  const double ray_share = std::min(1.0, t_render / t_generate);
  const double traversal_share = std::min(1.0, t_traversal / t_generate);
  return nlohmann::json{{"frames", s.synth_frames},
                      {"forearm", synth.forearm},
                      {"frames_per_second", s.synth_frames / t},
                      {"cpu_ms_per_frame", 1e3 * cpu / s.synth_frames},
                      // What the threads would reach with their cores to themselves.
                      {"frames_per_second_on_idle_cores", threads * s.synth_frames / cpu},
                      {"rays_per_frame", static_cast<double>(rays) / s.synth_frames},
                      {"labelled_pixels_per_frame", static_cast<double>(hand_pixels) / s.synth_frames},
                      {"one_thread_generate_ms_per_frame", 1e3 * t_generate / probe},
                      {"one_thread_pose_skin_refit_ms_per_frame", 1e3 * t_pose / probe},
                      {"one_thread_render_ms_per_frame", 1e3 * t_render / probe},
                      {"one_thread_render_pixel_coverage_ms_per_frame", 1e3 * t_render_pixels / probe},
                      {"pixel_coverage_rays_per_frame", static_cast<double>(rays_pixels) / probe},
                      {"one_thread_sampling_scene_noise_ms_per_frame", 1e3 * std::max(0.0, t_generate - t_pose - t_render) / probe},
                      {"one_thread_embree_traversal_ms_per_frame", 1e3 * t_traversal / probe},
                      {"embree_traversal_share_of_time", traversal_share},
                      {"render_share_of_time", ray_share},
                      // Everything that is not Embree's traversal: sampling, skinning, refit, ray
                      // set-up and output writing in render(), scene geometry and noise.
                      {"overhead_beyond_ray_casting_share", 1.0 - traversal_share},
                      {"target_frames_per_second", 2000}};
}

// 4. `hf-label synth` end to end: write_synthetic_pack against the same generate_all with the frames
// discarded (synthesis alone), both from the generator's construction on, on every thread, then the
// pack written with each chunk encoder, back to back. Wall time and the process's CPU time of each;
// the ratio is of frames per second. The top-level figures are the settings' encoder's.
nlohmann::json measure_writing(const SynthSettings& settings, const LabelBenchSettings& s) {
  SynthSettings st = settings;
  st.frames = s.synth_frames;
  const auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  std::size_t rays_alone = 0;
  auto t0 = std::chrono::steady_clock::now();
  double c0 = cpu_now();
  {
    const SyntheticFrameGenerator gen(st);
    gen.generate_all([&](SyntheticFrame&& f) { rays_alone += f.rays_cast; });
  }
  const double alone = seconds_since(t0), alone_cpu = cpu_now() - c0;
  const std::filesystem::path out = s.scratch_dir / fmt::format("hf_label_bench_{}.h5", static_cast<long>(getpid()));
  nlohmann::json result = {{"frames", st.frames},
                           {"forearm", st.forearm},
                           {"synthesis_alone_frames_per_second", st.frames / alone},
                           {"synthesis_alone_cpu_ms_per_frame", 1e3 * alone_cpu / st.frames},
                           {"target_written_over_alone_rate", 0.8},
                           {"pack_encoder", datasets::chunk_encoder_name(settings.pack_encoder)}};
  for (const datasets::ChunkEncoder encoder : {datasets::ChunkEncoder::kRunLength, datasets::ChunkEncoder::kLibdeflate}) {
    st.pack_encoder = encoder;
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_now();
    const std::size_t rays_written = write_synthetic_pack(st, out, "hf-label bench");
    const double written = seconds_since(t0), written_cpu = cpu_now() - c0;
    const std::uintmax_t bytes = std::filesystem::file_size(out);
    std::filesystem::remove(out);
    if (rays_written != rays_alone) throw core::Error("bench: the written synthesis cast other rays than the synthesis alone");
    const nlohmann::json figures = {{"written_frames_per_second", st.frames / written},
                                    {"written_over_alone_rate", alone / written},
                                    {"written_over_alone_cpu_rate", alone_cpu / written_cpu},
                                    {"written_cpu_ms_per_frame", 1e3 * written_cpu / st.frames},
                                    {"pack_bytes_per_frame", static_cast<double>(bytes) / st.frames}};
    result["encoders"][datasets::chunk_encoder_name(encoder)] = figures;
    if (encoder == settings.pack_encoder) result.update(figures);
  }
  return result;
}

}  // namespace

nlohmann::json run_label_bench(const LabelBenchSettings& s, const datasets::FrameSource* real_frames) {
  nlohmann::json out;
  const int threads = omp_get_max_threads();
  out["threads"] = threads;
  SynthSettings synth = s.synth;
  synth.frames = s.synth_frames;
  const SyntheticFrameGenerator gen(synth);
  const datasets::Camera cam = gen.camera();
  out["camera"] = cam.name;
  out["image_px"] = {cam.width_px, cam.height_px};

  // 1. Raw rays on a posed open hand at 350 mm (single thread: Embree's own speed).
  {
    HandRenderer r(gen.kinematics());
    const auto& k = *gen.kinematics();
    hand::HandPose p = k.rest_pose();
    apply_hand_shape(k, gesture_shape("grasp"), p);
    place_hand(k, facing_camera_rotation(k, cam), cam.uvd_to_xyz(Eigen::Vector3d(cam.width_px / 2.0, cam.height_px / 2.0, 350)), p);
    r.set_pose(p);
    nlohmann::json rays = nlohmann::json::object();
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    for (const auto& [name, w] : std::vector<std::pair<std::string, PacketWidth>>{
             {"single", PacketWidth::k1}, {"packet4", PacketWidth::k4}, {"packet8", PacketWidth::k8}, {"packet16", PacketWidth::k16}}) {
      for (bool boxed : {true, false}) {
        RenderSettings rs;
        rs.packet_width = w;
        rs.restrict_to_hand_box = boxed;
        std::size_t n = 0;
        const std::size_t repeats = boxed ? s.ray_repeats : std::max<std::size_t>(1, s.ray_repeats / 4);
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < repeats; ++i) n += r.render(cam, rs).rays_cast;
        const double t = seconds_since(t0);
        rays[name + (boxed ? "_hand_box" : "_whole_image")] = {{"rays_per_second", n / t},
                                                               {"frames_per_second", repeats / t},
                                                               {"rays_per_frame", n / repeats}};
      }
    }
    // The other culling choices with 16-wide packets, timed in thread CPU time like the renders
    // above would be on an idle core: 4x4 blocks any triangle's bounding box touches (no per-pixel
    // test), and covered pixels packed 16 to a packet across blocks.
    // The last also fills the optional per-pixel normals (RenderSettings::normals; synthesis does
    // not ask for them).
    for (const auto& [name, coverage, compact, normals] : std::vector<std::tuple<std::string, bool, bool, bool>>{
             {"packet16_hand_pixels", true, false, false},
             {"packet16_hand_blocks", false, false, false},
             {"packet16_hand_pixels_compacted", true, true, false},
             {"packet16_hand_blocks_with_normals", false, false, true}}) {
      RenderSettings rs;
      rs.pixel_coverage = coverage;
      rs.compact_lanes = compact;
      rs.normals = normals;
      std::size_t n = 0;
      const double t0 = thread_cpu_seconds();
      for (std::size_t i = 0; i < s.ray_repeats; ++i) n += r.render(cam, rs).rays_cast;
      const double t = thread_cpu_seconds() - t0;
      rays[name + "_cpu_time"] = {{"rays_per_second", n / t}, {"frames_per_second", s.ray_repeats / t}, {"rays_per_frame", n / s.ray_repeats}};
    }
    {
      // The per-pixel coverage test alone (projection and edge tests over every triangle).
      const PixelBox box = r.projected_box(cam, 1);
      std::size_t covered = 0;
      const double t0 = thread_cpu_seconds();
      for (std::size_t i = 0; i < s.ray_repeats; ++i)
        for (std::uint8_t c : r.covered_pixels(cam, box)) covered += c;
      out["coverage_test_ms_per_frame"] = 1e3 * (thread_cpu_seconds() - t0) / s.ray_repeats;
      out["covered_pixels_per_frame"] = covered / s.ray_repeats;
      out["mesh_triangles"] = r.scene().triangle_count();
      out["mesh_vertices"] = r.scene().vertex_count();
    }
    omp_set_num_threads(saved);
    out["raw_rays_one_thread"] = rays;
    out["packet16_vs_single_speedup"] = rays["packet16_hand_box"]["rays_per_second"].get<double>() /
                                        rays["single_hand_box"]["rays_per_second"].get<double>();
    out["hand_box_vs_whole_image_frame_speedup"] = rays["packet16_hand_box"]["frames_per_second"].get<double>() /
                                                   rays["packet16_whole_image"]["frames_per_second"].get<double>();
  }

  // 2. Synthetic frames: the pipeline (pose + skin + refit + render + label + noise), i.e. the
  // hand without the optional scene geometry, is the target figure; the same with the generated
  // forearm (scene geometry the demo's sets use) is reported beside it.
  {
    SynthSettings hand_only = synth;
    hand_only.forearm = false;
    SynthSettings with_forearm = synth;
    with_forearm.forearm = true;
    out["synthetic"] = measure_synthetic(SyntheticFrameGenerator(hand_only), s, threads);
    out["synthetic_with_forearm"] = measure_synthetic(SyntheticFrameGenerator(with_forearm), s, threads);
  }

  if (s.written) {
    const double load = core::bench::load_average_1min();
    out["synth_written"] = measure_writing(synth, s);
    out["synth_written"]["load_average_1min_before"] = load;
  }

  // 3. Relabelling real frames (decoded beforehand: the figure is IK + labelling, not PNG reading).
  if (real_frames && s.relabel_frames > 0) {
    struct Preloaded : datasets::FrameSource {
      std::vector<datasets::Frame> frames;
      const datasets::FrameSource* base;
      std::size_t size() const override { return frames.size(); }
      datasets::Frame load(std::size_t i) const override { return frames.at(i); }
      const datasets::JointLayout& layout() const override { return base->layout(); }
      datasets::Camera camera() const override { return base->camera(); }
      std::string name() const override { return base->name(); }
    } pre;
    pre.base = real_frames;
    const std::size_t n = std::min(s.relabel_frames, real_frames->size());
    for (std::size_t i = 0; i < n; ++i) pre.frames.push_back(real_frames->load(i));
    const auto t0 = std::chrono::steady_clock::now();
    const RelabelSummary sum = hf::labeling::relabel_source(pre, gen.kinematics(), RelabelSettings{}, {});
    const double t = seconds_since(t0);
    const nlohmann::json j = sum.to_json();
    out["relabel"] = {{"dataset", real_frames->name()},
                      {"frames", n},
                      {"frames_per_second", n / t},
                      {"ik_mean_residual_mm", j["ik_mean_residual_mm"]},
                      {"unlabelled_fraction_of_hand_pixels", j["unlabelled_fraction_of_hand_pixels"]}};
  }
  return out;
}

}  // namespace hf::labeling
