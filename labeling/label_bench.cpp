#include "labeling/label_bench.hpp"

#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"
#include "labeling/relabel.hpp"

#include <chrono>
#include <omp.h>

namespace hf {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

nlohmann::json run_label_bench(const LabelBenchSettings& s, const FrameSource* real_frames) {
  nlohmann::json out;
  const int threads = omp_get_max_threads();
  out["threads"] = threads;
  SynthSettings synth = s.synth;
  synth.frames = s.synth_frames;
  const SyntheticFrameGenerator gen(synth);
  const Camera cam = gen.camera();
  out["camera"] = cam.name;
  out["image_px"] = {cam.width_px, cam.height_px};

  // 1. Raw rays on a posed open hand at 350 mm (single thread: Embree's own speed).
  {
    HandRenderer r(gen.kinematics());
    const auto& k = *gen.kinematics();
    HandPose p = k.rest_pose();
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
    omp_set_num_threads(saved);
    out["raw_rays_one_thread"] = rays;
    out["packet16_vs_single_speedup"] = rays["packet16_hand_box"]["rays_per_second"].get<double>() /
                                        rays["single_hand_box"]["rays_per_second"].get<double>();
    out["hand_box_vs_whole_image_frame_speedup"] = rays["packet16_hand_box"]["frames_per_second"].get<double>() /
                                                   rays["packet16_whole_image"]["frames_per_second"].get<double>();
  }

  // 2. Synthetic frames, the whole pipeline except file writing, on all threads.
  {
    std::vector<std::unique_ptr<HandRenderer>> renderers(static_cast<std::size_t>(threads));
    for (auto& r : renderers) r = gen.make_renderer();
    std::size_t rays = 0, hand_pixels = 0;
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic, 8) reduction(+ : rays, hand_pixels)
    for (std::size_t i = 0; i < s.synth_frames; ++i) {
      const SyntheticFrame f = gen.generate(i, *renderers[static_cast<std::size_t>(omp_get_thread_num())]);
      rays += f.rays_cast;
      for (std::uint8_t l : f.frame.parts->labels) hand_pixels += l < kLabelledPartCount;
    }
    const double t = seconds_since(t0);
    // The share of ray casting, measured on one thread over the first frames: the whole generate()
    // against the render() call alone (block culling, packet set-up and Embree traversal) on the same
    // poses.
    const std::size_t probe = std::min<std::size_t>(s.synth_frames, 400);
    HandRenderer& r0 = *renderers[0];
    double t_generate = 0, t_render = 0;
    {
      const auto g0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < probe; ++i) gen.generate(i, r0);
      t_generate = seconds_since(g0);
      RenderSettings rs;
      rs.packet_width = synth.packet_width;
      rs.normals = true;
      for (std::size_t i = 0; i < probe; ++i) {
        const SyntheticFrame f = gen.generate(i, r0);  // poses the renderer with frame i's pose
        const auto r1 = std::chrono::steady_clock::now();
        const RenderedFrame rf = r0.render(gen.camera(), rs);
        t_render += seconds_since(r1);
      }
    }
    const double ray_share = std::min(1.0, t_render / t_generate);
    out["synthetic"] = {{"frames", s.synth_frames},
                        {"frames_per_second", s.synth_frames / t},
                        {"rays_per_frame", static_cast<double>(rays) / s.synth_frames},
                        {"labelled_pixels_per_frame", static_cast<double>(hand_pixels) / s.synth_frames},
                        {"ray_casting_share_of_time", ray_share},
                        {"one_thread_generate_ms_per_frame", 1e3 * t_generate / probe},
                        {"one_thread_render_ms_per_frame", 1e3 * t_render / probe},
                        {"overhead_beyond_ray_casting_share", 1.0 - ray_share},
                        {"target_frames_per_second", 2000}};
  }

  // 3. Relabelling real frames (decoded beforehand: the figure is IK + labelling, not PNG reading).
  if (real_frames && s.relabel_frames > 0) {
    struct Preloaded : FrameSource {
      std::vector<Frame> frames;
      const FrameSource* base;
      std::size_t size() const override { return frames.size(); }
      Frame load(std::size_t i) const override { return frames.at(i); }
      const JointLayout& layout() const override { return base->layout(); }
      Camera camera() const override { return base->camera(); }
      std::string name() const override { return base->name(); }
    } pre;
    pre.base = real_frames;
    const std::size_t n = std::min(s.relabel_frames, real_frames->size());
    for (std::size_t i = 0; i < n; ++i) pre.frames.push_back(real_frames->load(i));
    const auto t0 = std::chrono::steady_clock::now();
    const RelabelSummary sum = hf::relabel_source(pre, gen.kinematics(), RelabelSettings{}, {});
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

}  // namespace hf
