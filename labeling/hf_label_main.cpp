// hf-label: synthetic datasets, relabelling of annotated frames, overlays, ICVL export, benchmark.
#include "datasets/core/atomic_write.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/tool_cli.hpp"
#include "datasets/core/tool_init.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/dataset_registry.hpp"
#include "labeling/bench/label_bench.hpp"
#include "labeling/icvl_export.hpp"
#include "labeling/overlay.hpp"
#include "labeling/pose_params.hpp"
#include "labeling/relabel.hpp"
#include "labeling/synth_config.hpp"

#include <CLI/CLI.hpp>
#include <optional>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <omp.h>

namespace {

void write_json(const std::string& path, const nlohmann::json& j) {
  if (!path.empty()) hf::core::write_file_atomically(path, j.dump(2) + "\n");
}

std::vector<std::size_t> parse_frame_list(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      if (item.empty() || item.front() < '0' || item.front() > '9') throw std::invalid_argument(item);  // stoul wraps "-1"
      const unsigned long v = std::stoul(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw hf::core::Error(fmt::format("--frame-indices: '{}' is not a frame index", item));
    }
  }
  return out;
}

int run_synth(const std::string& config, const std::string& camera, std::optional<std::size_t> frames,
              std::optional<std::size_t> frames_per_sequence, std::optional<std::uint64_t> seed, const std::string& out,
              const std::string& icvl_out, const std::string& json_path, const std::string& encoder) {
  hf::labeling::SynthSettings s = config.empty() ? hf::labeling::SynthSettings{} : hf::labeling::load_synth_config(config);
  if (!camera.empty()) s.camera = camera;
  if (frames) s.frames = *frames;
  if (frames_per_sequence) s.sequence.frames_per_sequence = *frames_per_sequence;
  if (seed) s.seed = *seed;
  if (!encoder.empty()) s.pack_encoder = hf::datasets::chunk_encoder_from_name(encoder);
  s.validate();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t rays = 0;
  {
    hf::core::Progress progress("synth", s.frames);
    rays = hf::labeling::write_synthetic_pack(s, out, "hf-label synth", &progress);
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j = {{"output", out},        {"frames", s.frames}, {"seed", s.seed}, {"camera", s.camera},
                      {"rays_cast", rays},    {"seconds", sec},     {"frames_per_second_including_writing", s.frames / sec}};
  if (!icvl_out.empty()) {
    const hf::datasets::DatasetPack pack(out);
    hf::core::Progress progress("icvl export", pack.size());
    hf::labeling::write_icvl_dataset(pack, icvl_out, {}, &progress);
    j["icvl_output"] = icvl_out;
  }
  fmt::print("{:<40} {}\n", "output", out);
  fmt::print("{:<40} {}\n", "frames", s.frames);
  fmt::print("{:<40} {}\n", "seed", s.seed);
  fmt::print("{:<40} {}\n", "camera", s.camera);
  fmt::print("{:<40} {:.1f}\n", "rays cast per frame", double(rays) / s.frames);
  fmt::print("{:<40} {:.1f}\n", "frames per second (including writing)", s.frames / sec);
  if (!icvl_out.empty()) fmt::print("{:<40} {}\n", "ICVL-format copy", icvl_out);
  write_json(json_path, j);
  return 0;
}

int run_relabel(const std::string& dataset, const std::string& root, const std::vector<std::string>& sequences,
                const std::string& out, hf::labeling::RelabelSettings rs, const std::string& overlay_dir, std::size_t overlay_every,
                const std::string& json_path, bool per_part, const std::string& side) {
  hf::datasets::DatasetOptions o;
  o.sequences = sequences;
  const hf::datasets::OpenedDataset ds = hf::datasets::open_dataset(dataset, root, o);
  for (const auto& note : ds.notes) fmt::print(stderr, "hf-label: note: {}\n", note);
  const hf::datasets::FrameSource& src = *ds.source;
  const auto kin = std::make_shared<const hf::hand::HandKinematics>(std::make_shared<hf::hand::HandRig>(
      hf::hand::load_default_hand_rig(side == "left" ? hf::hand::Handedness::kLeft : hf::hand::Handedness::kRight)));
  std::unique_ptr<hf::datasets::DatasetPackWriter> writer;
  if (!out.empty()) {
    hf::datasets::PackHeader h;
    h.camera = src.camera();
    h.joint_layout = src.layout().name();
    h.pose_param_names = hf::labeling::pose_param_names();
    h.with_parts = true;
    h.provenance.tool = "hf-label relabel";
    h.provenance.config = {{"dataset", ds.config}, {"relabel", rs.to_json()}, {"hand", side}};
    writer = std::make_unique<hf::datasets::DatasetPackWriter>(out, h);
  }
  if (!overlay_dir.empty()) std::filesystem::create_directories(overlay_dir);
  std::size_t index = 0;
  const std::size_t n = rs.max_frames ? std::min(rs.max_frames, src.size()) : src.size();
  hf::labeling::RelabelSummary sum;
  {
    hf::core::Progress progress("relabel", n);
    sum = hf::labeling::relabel_source(
        src, kin, rs,
        [&](hf::labeling::FrameRelabel&& f) {
          if (writer) writer->append(f.frame, hf::labeling::pose_params(f.ik.pose));
          if (!overlay_dir.empty() && overlay_every > 0 && index % overlay_every == 0) {
            std::string name = f.frame.id;
            std::replace(name.begin(), name.end(), '/', '_');
            hf::labeling::write_overlay_png(f.frame, std::filesystem::path(overlay_dir) / (name + ".png"));
          }
          ++index;
        },
        &progress);
  }
  if (writer) writer->commit();
  nlohmann::json j = sum.to_json();
  j["dataset"] = ds.config;
  if (!out.empty()) j["output"] = out;
  fmt::print("{:<44} {}\n", "frames", sum.frames);
  fmt::print("{:<44} {:.2f}\n", "IK mean joint residual (mm)", j["ik_mean_residual_mm"].get<double>());
  fmt::print("{:<44} {:.2f}\n", "IK worst frame mean residual (mm)",
             sum.ik_mean_residual_mm.empty() ? 0.0 : *std::max_element(sum.ik_mean_residual_mm.begin(), sum.ik_mean_residual_mm.end()));
  fmt::print("{:<44} {}\n", "hand pixels", sum.stats.hand_pixels());
  fmt::print("{:<44} {:.2f} %\n", "labelled (ray hit agrees with depth)", 100.0 * sum.stats.agree / std::max<std::size_t>(1, sum.stats.hand_pixels()));
  fmt::print("{:<44} {:.2f} %\n", "unlabelled hand pixels", 100.0 * sum.stats.unlabelled_fraction());
  fmt::print("{:<44} {:.2f} %\n", "  of which: measured behind the model", 100.0 * sum.stats.measured_behind / std::max<std::size_t>(1, sum.stats.hand_pixels()));
  fmt::print("{:<44} {:.2f} %\n", "  of which: measured in front of the model", 100.0 * sum.stats.measured_front / std::max<std::size_t>(1, sum.stats.hand_pixels()));
  fmt::print("{:<44} {:.2f} %\n", "  of which: missed by the model", 100.0 * sum.stats.missed_hand / std::max<std::size_t>(1, sum.stats.hand_pixels()));
  fmt::print("{:<44} {:.2f} %\n", "ray-cast vs nearest-bone label agreement", 100.0 * sum.nearest_agreement.fraction());
  fmt::print("\n{:<14} {:>18}\n", "joint", "IK residual mm");
  for (int c = 0; c < hf::datasets::canonical::kCount; ++c)
    fmt::print("{:<14} {:>18.2f}\n", hf::datasets::canonical_layout().joint_name(c), j["ik_mean_residual_per_joint_mm"][hf::datasets::canonical_layout().joint_name(c)].get<double>());
  if (per_part) {
    fmt::print("\n{:<12} {:>12} {:>22}\n", "part", "pixels", "nearest-bone agrees %");
    for (int p = 0; p < hf::datasets::kLabelledPartCount; ++p) {
      const auto& a = sum.nearest_agreement;
      const double f = a.compared_per_part[p] ? 100.0 * a.agreed_per_part[p] / a.compared_per_part[p] : 0.0;
      fmt::print("{:<12} {:>12} {:>22.2f}\n", hf::datasets::part_name(p), a.compared_per_part[p], f);
      j["ray_vs_nearest_bone_agreement_per_part"][std::string(hf::datasets::part_name(p))] = {{"pixels", a.compared_per_part[p]}, {"agreement", f / 100.0}};
    }
  }
  write_json(json_path, j);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hf::core::init_tool();
  CLI::App app{"hf-label: Embree ray-cast labelling and synthetic depth data for hand pose estimation"};
  app.require_subcommand(1);
  hf::core::cli::add_common_flags(app, {.threads = true});

  auto* synth = app.add_subcommand("synth", "render a synthetic dataset pack (depth, part labels, joints, pose)");
  std::string s_config, s_camera, s_out, s_icvl, s_json, s_encoder;
  std::optional<std::size_t> s_frames, s_frames_per_sequence;
  std::optional<std::uint64_t> s_seed;
  synth->add_option("--config", s_config, "TOML file with every sampler, noise and scene setting (flags override it)");
  synth->add_option("--camera", s_camera, "camera preset: icvl, nyu, cvar, dexter1, kinect2 (default icvl)");
  synth->add_option("--frames", s_frames, "number of frames (default 1000)")
      ->check(hf::core::cli::in_range(std::size_t{1}, hf::core::kMaxFrames));
  synth->add_option("--frames-per-sequence", s_frames_per_sequence,
                    "cut the set into smooth sequences of this many frames (0: independent frames; [sequence] in the config)")
      ->check(hf::core::cli::in_range(std::size_t{0}, hf::core::kMaxFrames));
  synth->add_option("--seed", s_seed, "random seed (default 1); the same seed gives the same bytes")
      ->check(hf::core::cli::in_range(std::uint64_t{0}, hf::core::kMaxSeed));
  synth->add_option("--pack-encoder", s_encoder,
                    "how the image chunks are deflated: run-length (default) or libdeflate; both stock shuffle + deflate (pack_encoder in the config)")
      ->check(CLI::IsMember({"run-length", "libdeflate"}));
  synth->add_option("--out", s_out, "output HDF5 pack")->required();
  synth->add_option("--icvl-out", s_icvl, "also write the set in ICVL's on-disk format into this folder");
  synth->add_option("--json", s_json, "also write the figures as JSON");

  auto* relabel = app.add_subcommand("relabel", "fit the rig to annotated frames by IK and label every pixel by ray casting");
  auto* compare = app.add_subcommand("compare", "report how ray-cast labels agree with the nearest-bone baseline, per part");
  std::string r_dataset = "cvar", r_root, r_out, r_overlays, r_json;
  std::vector<std::string> r_sequences;
  std::size_t r_every = 50;
  hf::labeling::RelabelSettings rs;
  bool no_bone_scales = false;
  std::string r_side = "right";
  double wrist_weight = 1.0;
  for (CLI::App* c : {relabel, compare}) {
    c->add_option("--dataset", r_dataset, "dataset name (icvl, nyu, dexter1, cvar, mshd, pack; default cvar)");
    c->add_option("--root", r_root, "dataset root folder (or pack file)")->required();
    c->add_option("--sequences", r_sequences, "only these sequences / folders (e.g. P1 P3)");
    c->add_option("--max-frames", rs.max_frames, "relabel at most this many frames (0 = all)")
        ->check(hf::core::cli::in_range(std::size_t{0}, hf::core::kMaxFrames));
    c->add_option("--tolerance-mm", rs.label.agreement_tolerance_mm, "hit-to-measurement distance counted as agreement (default 20)")
        ->check(hf::core::cli::in_range(0.0, 1000.0, true));
    c->add_option("--hand-region-mm", rs.label.hand_region_mm, "distance from the skeleton within which a missed pixel is a hand pixel (default 30)")
        ->check(hf::core::cli::in_range(0.0, 1000.0, true));
    c->add_option("--side", r_side, "which rigged hand to fit: left or right (default right)")
        ->check(CLI::IsMember({"left", "right"}));
    c->add_option("--wrist-weight", wrist_weight, "IK weight of the wrist joint (default 1; below 0.5 it is left out of the palm alignment)")
        ->check(hf::core::cli::in_range(0.0, 100.0));
    c->add_option("--surface-offset-mm", rs.surface_to_joint_depth_mm,
                  "move annotated joints this far back along their viewing rays before fitting (skin-surface annotations; default 0)")
        ->check(hf::core::cli::in_range(0.0, 100.0));
    c->add_option("--align-depth", rs.depth_alignment_iterations,
                  "after IK, slide the hand along its viewing ray to the measured depth this many times (median "
                  "depth difference; default 0)")
        ->check(hf::core::cli::in_range(0, 100));
    c->add_option("--align-window-mm", rs.depth_alignment_window_mm,
                  "depth differences beyond this are left out of the alignment's median (default 40)")
        ->check(hf::core::cli::in_range(0.0, 1000.0, true));
    c->add_flag("--no-bone-scales", no_bone_scales, "fit only the global scale, not per-bone lengths");
    c->add_option("--json", r_json, "also write the figures as JSON");
  }
  relabel->add_option("--out", r_out, "output HDF5 pack with the part labels and fitted poses");
  relabel->add_option("--overlays", r_overlays, "write overlay PNGs of every --overlay-every'th frame into this folder");
  relabel->add_option("--overlay-every", r_every, "overlay spacing in frames (default 50)")
      ->check(hf::core::cli::in_range(std::size_t{1}, hf::core::kMaxFrames));

  auto* overlay = app.add_subcommand("overlay", "PNG images of depth with part colours and joints, for people to look at");
  std::string o_pack, o_dataset, o_root, o_dir, o_frames = "0,1,2,3";
  int o_scale = 2;
  overlay->add_option("--data", o_pack, "a dataset pack (hf-label synth / relabel output)");
  overlay->add_option("--dataset", o_dataset, "or a dataset by name (with --root)");
  overlay->add_option("--root", o_root, "dataset root");
  overlay->add_option("--frame-indices", o_frames, "comma-separated frame indices (default 0,1,2,3)");
  overlay->add_option("--scale", o_scale, "enlargement factor (default 2)")->check(hf::core::cli::in_range(1, 16));
  overlay->add_option("--out", o_dir, "folder for the PNGs")->required();

  auto* icvl = app.add_subcommand("export-icvl", "write a pack in ICVL's on-disk format (16-bit PNGs + labels.txt)");
  std::string e_pack, e_out, e_seq = "synth";
  icvl->add_option("--data", e_pack, "input dataset pack")->required();
  icvl->add_option("--out", e_out, "output folder (replaced when complete)")->required();
  icvl->add_option("--sequence", e_seq, "sequence folder name (default synth)");

  auto* bench = app.add_subcommand("bench", "measure ray, synthesis and relabelling throughput");
  hf::labeling::LabelBenchSettings bs;
  std::string b_cvar = std::string(HANDFORGE_DEFAULT_SHARED_DATA) + "/cvar", b_json, b_camera = "icvl";
  bench->add_option("--frames", bs.synth_frames, "synthetic frames to time (default 4000)")
      ->check(hf::core::cli::in_range(std::size_t{1}, hf::core::kMaxFrames));
  bench->add_option("--camera", b_camera, "camera preset for the synthetic frames (default icvl, 320x240)");
  bench->add_option("--root", b_cvar, "CVAR root for the relabel figure ('' to skip)");
  bench->add_option("--relabel-frames", bs.relabel_frames, "CVAR frames to relabel (default 200; 0 skips)")
      ->check(hf::core::cli::in_range(std::size_t{0}, hf::core::kMaxFrames));
  bench->add_flag("!--no-written", bs.written, "skip timing hf-label synth with the pack written");
  bench->add_option("--json", b_json, "also write the figures as JSON");

  if (const std::optional<int> code = hf::core::cli::parse_tool(app, argc, argv)) return *code;
  try {
    if (*synth)
      hf::core::check_outputs_distinct({{"--config", s_config}},
                                       {.files = {{"--out", s_out}, {"--json", s_json}}, .replaced_folders = {{"--icvl-out", s_icvl}}});
    if (*relabel)
      hf::core::check_outputs_distinct({{"--root", r_root}},
                                       {.files = {{"--out", r_out}, {"--json", r_json}}, .folders = {{"--overlays", r_overlays}}});
    if (*compare) hf::core::check_outputs_distinct({{"--root", r_root}}, {.files = {{"--json", r_json}}});
    if (*overlay) hf::core::check_outputs_distinct({{"--data", o_pack}, {"--root", o_root}}, {.folders = {{"--out", o_dir}}});
    if (*icvl) hf::core::check_outputs_distinct({{"--data", e_pack}}, {.replaced_folders = {{"--out", e_out}}});
    if (*bench) hf::core::check_outputs_distinct({{"--root", b_cvar}}, {.files = {{"--json", b_json}}});
    rs.ik.fit_bone_scales = !no_bone_scales;
    rs.ik.joint_weight[hf::datasets::canonical::kWrist] = wrist_weight;
    if (*synth) return run_synth(s_config, s_camera, s_frames, s_frames_per_sequence, s_seed, s_out, s_icvl, s_json, s_encoder);
    if (*relabel) return run_relabel(r_dataset, r_root, r_sequences, r_out, rs, r_overlays, r_every, r_json, false, r_side);
    if (*compare) return run_relabel(r_dataset, r_root, r_sequences, "", rs, "", 0, r_json, true, r_side);
    if (*overlay) {
      std::unique_ptr<hf::datasets::FrameSource> src;
      if (!o_pack.empty()) src = std::make_unique<hf::datasets::DatasetPack>(o_pack);
      else if (!o_dataset.empty()) src = hf::datasets::open_dataset(o_dataset, o_root).source;
      else throw hf::core::Error("overlay: give --data FILE or --dataset NAME --root DIR");
      const std::vector<std::size_t> frame_list = parse_frame_list(o_frames);  // before anything is written
      std::filesystem::create_directories(o_dir);
      hf::labeling::OverlaySettings os;
      os.upscale = o_scale;
      for (std::size_t i : frame_list) {
        if (i >= src->size()) throw hf::core::Error(fmt::format("overlay: frame {} is beyond the {} frames of {}", i, src->size(), src->name()));
        const hf::datasets::Frame f = src->load(i);
        std::string name = f.id.empty() ? fmt::format("frame_{:06d}", i) : f.id;
        std::replace(name.begin(), name.end(), '/', '_');
        const auto path = std::filesystem::path(o_dir) / (name + ".png");
        hf::labeling::write_overlay_png(f, path, os);
        fmt::print("{}\n", path.string());
      }
      return 0;
    }
    if (*icvl) {
      const hf::datasets::DatasetPack pack(e_pack);
      hf::core::Progress progress("icvl export", pack.size());
      const std::size_t n = hf::labeling::write_icvl_dataset(pack, e_out, {e_seq, 32001}, &progress);
      fmt::print("wrote {} frames in ICVL format to {}\n", n, e_out);
      return 0;
    }
    if (*bench) {
      bs.synth.camera = b_camera;
      std::unique_ptr<hf::datasets::FrameSource> cvar;
      if (!b_cvar.empty() && std::filesystem::exists(b_cvar)) cvar = hf::datasets::open_dataset("cvar", b_cvar).source;
      const nlohmann::json j = hf::labeling::run_label_bench(bs, cvar.get());
      const auto& r = j["raw_rays_one_thread"];
      fmt::print("hf-label bench ({} threads, camera {} {}x{})\n\n", j["threads"].get<int>(), j["camera"].get<std::string>(),
                 j["image_px"][0].get<int>(), j["image_px"][1].get<int>());
      fmt::print("{:<44} {:>10} {:>14} {:>14}\n", "raw rays, one thread", "Mrays/s", "frames/s", "rays/frame");
      for (const auto& [k, v] : r.items())
        fmt::print("{:<44} {:>10.2f} {:>14.1f} {:>14}\n", k, v["rays_per_second"].get<double>() / 1e6,
                   v["frames_per_second"].get<double>(), v["rays_per_frame"].get<std::size_t>());
      fmt::print("{:<34} {:>16.2f}x\n", "16-wide packets vs single rays", j["packet16_vs_single_speedup"].get<double>());
      fmt::print("{:<34} {:>16.2f}x\n", "hand box vs whole image", j["hand_box_vs_whole_image_frame_speedup"].get<double>());
      fmt::print("{:<34} {:>16.3f}\n", "per-pixel coverage test ms/frame", j["coverage_test_ms_per_frame"].get<double>());
      fmt::print("{:<34} {:>16}\n", "covered pixels per frame", j["covered_pixels_per_frame"].get<std::size_t>());
      fmt::print("{:<34} {:>16}\n", "mesh triangles / vertices",
                 fmt::format("{} / {}", j["mesh_triangles"].get<int>(), j["mesh_vertices"].get<int>()));
      for (const char* key : {"synthetic", "synthetic_with_forearm"}) {
        const auto& sy = j[key];
        const bool target = std::string(key) == "synthetic";
        fmt::print("\n{:<48} {:>12.1f}{}\n",
                   target ? "synthetic frames/s, hand (pose+skin+refit+render+noise)" : "synthetic frames/s with the forearm",
                   sy["frames_per_second"].get<double>(),
                   target ? fmt::format("  (target {})", sy["target_frames_per_second"].get<int>()) : std::string());
        fmt::print("{:<48} {:>12.1f}\n", "  on idle cores (from thread CPU time)", sy["frames_per_second_on_idle_cores"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "CPU ms per synthetic frame", sy["cpu_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.1f}\n", "labelled pixels per synthetic frame", sy["labelled_pixels_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.1f}\n", "rays per synthetic frame", sy["rays_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.1f}\n", "  with the per-pixel coverage test", sy["pixel_coverage_rays_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "one thread: generate ms/frame", sy["one_thread_generate_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "one thread: pose + skin + refit ms/frame", sy["one_thread_pose_skin_refit_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "one thread: render (ray casting) ms/frame", sy["one_thread_render_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "  of which inside Embree's intersect calls", sy["one_thread_embree_traversal_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "  with the per-pixel coverage test", sy["one_thread_render_pixel_coverage_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>12.3f}\n", "one thread: sampling + scene + noise ms/frame", sy["one_thread_sampling_scene_noise_ms_per_frame"].get<double>());
        fmt::print("{:<48} {:>11.1f}%\n", "time beyond Embree's traversal (target < 50%)", 100.0 * sy["overhead_beyond_ray_casting_share"].get<double>());
      }
      if (j.contains("synth_written")) {
        const auto& w = j["synth_written"];
        fmt::print("\n{:<48} {:>12}\n", "hf-label synth end to end (all threads)",
                   fmt::format("{} frames, load {:.2f}", w["frames"].get<std::size_t>(), w["load_average_1min_before"].get<double>()));
        fmt::print("{:<48} {:>12.1f}\n", "  synthesis alone frames/s", w["synthesis_alone_frames_per_second"].get<double>());
        fmt::print("{:<48} {:>12.1f}\n", "  with the pack written frames/s", w["written_frames_per_second"].get<double>());
        fmt::print("{:<48} {:>11.1f}%  (target {:.0f}%)\n", "  written / alone", 100.0 * w["written_over_alone_rate"].get<double>(),
                   100.0 * w["target_written_over_alone_rate"].get<double>());
        fmt::print("{:<48} {:>12.3f} / {:.3f}  ({:.1f}% of the CPU rate)\n", "  CPU ms per frame alone / written",
                   w["synthesis_alone_cpu_ms_per_frame"].get<double>(), w["written_cpu_ms_per_frame"].get<double>(),
                   100.0 * w["written_over_alone_cpu_rate"].get<double>());
        fmt::print("{:<48} {:>12.0f}\n", "  pack bytes per frame", w["pack_bytes_per_frame"].get<double>());
        for (const auto& [name, e] : w["encoders"].items())
          fmt::print("{:<48} {:>11.1f}%  CPU {:.1f}%, {:.3f} CPU ms, {:.0f} bytes per frame\n", fmt::format("  chunk encoder {}: written / alone", name),
                     100.0 * e["written_over_alone_rate"].get<double>(), 100.0 * e["written_over_alone_cpu_rate"].get<double>(),
                     e["written_cpu_ms_per_frame"].get<double>(),
                     e["pack_bytes_per_frame"].get<double>());
      }
      if (j.contains("relabel")) {
        const auto& rl = j["relabel"];
        fmt::print("\n{:<48} {:>12.1f}\n", "CVAR relabel frames/s (IK + ray labelling)", rl["frames_per_second"].get<double>());
        fmt::print("{:<48} {:>12.2f}\n", "CVAR IK mean residual (mm)", rl["ik_mean_residual_mm"].get<double>());
      } else {
        fmt::print("\nCVAR relabel: skipped (no data at '{}')\n", b_cvar);
      }
      write_json(b_json, j);
      return 0;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-label: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
