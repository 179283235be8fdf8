#include "models/runtime/bench/runtime_bench.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "eval/predict/predictor_registry.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/runtime/export/hand_part_forest_export.hpp"
#include "models/runtime/handforge_runtime.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

namespace hf::runtime {

namespace {
using Clock = std::chrono::steady_clock;

template <typename F>
double best_seconds(int repeats, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}
}  // namespace

std::string run_runtime_bench(const RuntimeBenchSettings& s) {
  const std::filesystem::path hfrt_path =
      std::filesystem::temp_directory_path() / fmt::format("hf_export_bench_{}.hfrt", std::filesystem::path(s.model).stem().string());
  core::Provenance provenance;
  provenance.tool = "hf-export bench";
  export_hand_part_forest(s.model, hfrt_path, ForestExportSettings{}, provenance);
  const std::uintmax_t h5_bytes = std::filesystem::file_size(s.model), rt_bytes = std::filesystem::file_size(hfrt_path);
  const double h5_load_s = best_seconds(s.repeats, [&] { (void)forest::load_hand_part_forest(s.model); });
  const double rt_load_s = best_seconds(s.repeats, [&] { (void)hfrt::Model::from_file(hfrt_path.string()); });

  // The toolchain as hf-predict runs it: the family chosen by the model's kind, default flags.
  auto factory = predict::predictor_family_for_model(s.model).make_factory();
  CLI::App flags;
  factory->add_flags(flags);
  flags.parse(std::vector<std::string>{});
  const std::unique_ptr<predict::Predictor> predictor = factory->create(s.model);
  const hfrt::Model runtime = hfrt::Model::from_file(hfrt_path.string());
  std::filesystem::remove(hfrt_path);

  const datasets::DatasetPack pack(s.pack);
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(s.frames), pack.size());
  if (n == 0) throw core::Error(fmt::format("hf-export bench: {} holds no frames", s.pack));
  std::vector<datasets::Frame> frames;
  for (std::size_t i = 0; i < n; ++i) frames.push_back(pack.load(i));
  // The runtime's input: the depth, the intrinsics and the centre of the valid joints (what the
  // toolchain's segmentation radius is centred on).
  auto runtime_label = [&](const datasets::Frame& f) {
    double centre[3] = {0, 0, 0};
    int valid = 0;
    for (int j = 0; j < f.joints.size(); ++j)
      if (f.joints.valid[j]) centre[0] += f.joints.xyz_mm(0, j), centre[1] += f.joints.xyz_mm(1, j), centre[2] += f.joints.xyz_mm(2, j), ++valid;
    for (double& c : centre) c /= std::max(1, valid);
    const hfrt::Intrinsics c{f.camera.fx_px, f.camera.fy_px, f.camera.cx_px, f.camera.cy_px, f.camera.y_up};
    return runtime.label(f.depth.depth_mm().data(), f.depth.width(), f.depth.height(), c, valid > 0 ? centre : nullptr);
  };
  // Agreement first (outside the timed passes): identical label images, joint differences.
  std::size_t pixels = 0, identical = 0;
  double max_joint_mm = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const predict::FramePrediction p = predictor->predict(frames[i], i);
    const hfrt::Labelling l = runtime_label(frames[i]);
    pixels += l.pixel.size();
    identical += l.labels == p.parts->image.labels ? 1 : 0;
    for (int j = 0; j < p.joints.size() && j < hfrt::kJointCount; ++j)
      if (p.joints.valid[j] && l.joints[static_cast<std::size_t>(j)].valid)
        for (int a = 0; a < 3; ++a)
          max_joint_mm = std::max(max_joint_mm, std::abs(l.joints[static_cast<std::size_t>(j)].xyz_mm[a] - p.joints.xyz_mm(a, j)));
  }
  const double toolchain_s = best_seconds(s.repeats, [&] {
    for (std::size_t i = 0; i < n; ++i) (void)predictor->predict(frames[i], i);
  });
  const double runtime_s = best_seconds(s.repeats, [&] {
    for (const datasets::Frame& f : frames) (void)runtime_label(f);
  });

  const nlohmann::json figures = {
      {"model", s.model}, {"data", s.pack}, {"frames", n}, {"repeats", s.repeats}, {"hand_pixels", pixels},
      {"frames_with_identical_labels", identical}, {"max_joint_difference_mm", max_joint_mm},
      {"hdf5_model_bytes", h5_bytes}, {"runtime_file_bytes", rt_bytes},
      {"hdf5_load_ms", h5_load_s * 1e3}, {"runtime_load_ms", rt_load_s * 1e3},
      {"toolchain_ms_per_frame", toolchain_s * 1e3 / static_cast<double>(n)},
      {"runtime_ms_per_frame", runtime_s * 1e3 / static_cast<double>(n)},
      {"load_average", load_average()}};
  if (!s.json.empty()) core::write_file_atomically(s.json, figures.dump(2) + "\n");
  return fmt::format(
      "hf-export bench: {} ({} frames of {}, {} hand pixels per pass, best of {}; load average {})\n"
      "  agreement     {} of {} frames with identical labels, joints within {:.2g} mm\n"
      "  file size     HDF5 {:>10} B   runtime {:>10} B   ({:.2f}x)\n"
      "  load          HDF5 {:>10.2f} ms  runtime {:>10.2f} ms  ({:.2f}x)\n"
      "  label, 1 thread  toolchain {:.3f} ms/frame   runtime {:.3f} ms/frame   (runtime/toolchain {:.2f}x)\n",
      s.model, n, s.pack, pixels, s.repeats, load_average(), identical, n, max_joint_mm, h5_bytes, rt_bytes, static_cast<double>(rt_bytes) / static_cast<double>(h5_bytes),
      h5_load_s * 1e3, rt_load_s * 1e3, rt_load_s / h5_load_s, toolchain_s * 1e3 / static_cast<double>(n),
      runtime_s * 1e3 / static_cast<double>(n), runtime_s / toolchain_s);
}

}  // namespace hf::runtime
