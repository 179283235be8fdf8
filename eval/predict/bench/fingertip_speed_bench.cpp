#include "eval/predict/bench/fingertip_speed_bench.hpp"

#include "datasets/core/bench_clock.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/core/random_stream.hpp"
#include "labeling/fingertip_scenes/synthetic_hand.hpp"

#include <chrono>
#include <ctime>
#include <fmt/format.h>

namespace hf::predict {

using core::bench::thread_cpu_seconds;

double paper_frames_per_second(const std::string& configuration) {
  if (configuration == "hand") return 45;
  if (configuration == "hand+clutter") return 42;
  if (configuration == "hand+clutter+plane") return 36;
  return 0;
}

std::vector<SpeedResult> run_speed_benchmark(const fingertip::HandModelEstimator& estimator, const datasets::Camera& camera,
                                             std::size_t frames_per_configuration, int repeats, std::uint64_t seed) {
  std::vector<SpeedResult> out;
  core::FrameRandomStream rng(seed, 0);
  for (const std::string& config : labeling::benchmark_configurations()) {
    std::vector<datasets::DepthImage> scenes;
    for (std::size_t i = 0; i < frames_per_configuration; ++i) scenes.push_back(labeling::make_benchmark_scene(camera, config, rng));
    SpeedResult r;
    r.configuration = config;
    r.paper_fps = paper_frames_per_second(config);
    std::size_t found = 0, tips = 0;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    for (int k = 0; k < repeats; ++k)
      for (const datasets::DepthImage& d : scenes) {
        const fingertip::HandModel m = estimator.estimate(d, camera);
        found += m.found;
        tips += m.detected_fingertips;
      }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.cpu_seconds = thread_cpu_seconds() - cpu_start;
    r.frames = scenes.size() * static_cast<std::size_t>(repeats);
    r.frames_per_second = r.seconds > 0 ? r.frames / r.seconds : 0;
    r.frames_per_cpu_second = r.cpu_seconds > 0 ? r.frames / r.cpu_seconds : 0;
    r.hand_found_fraction = r.frames ? static_cast<double>(found) / r.frames : 0;
    r.mean_fingertips = r.frames ? static_cast<double>(tips) / r.frames : 0;
    out.push_back(r);
  }
  return out;
}

nlohmann::json run_speed_benchmark_report(const fingertip::HandModelEstimator& est, std::size_t frames, int repeats, std::uint64_t seed,
                                          const nlohmann::json& config) {
  const auto results = run_speed_benchmark(est, datasets::cvar_camera(), frames, repeats, seed);
  fmt::print("single thread, synthetic 320x240 scenes (CVAR camera); paper: Intel i5-9600K, single thread\n");
  fmt::print("fps: frames over wall time; fps (CPU): over the thread's CPU time (what a shared machine does not inflate)\n");
  fmt::print("{:<20} {:>8} {:>10} {:>12} {:>11} {:>10} {:>10}\n", "configuration", "frames", "fps", "fps (CPU)",
             "paper fps", "hand found", "tips/frame");
  nlohmann::json j{{"provenance", core::Provenance{"hf-predict bench", core::tool_version(), core::git_revision(), seed, config}.to_json()},
                   {"paper_hardware", "Intel i5-9600K, single thread, no GPU (Table 2)"}};
  for (const auto& r : results) {
    fmt::print("{:<20} {:>8} {:>10.1f} {:>12.1f} {:>11.0f} {:>9.1f}% {:>10.2f}\n", r.configuration, r.frames,
               r.frames_per_second, r.frames_per_cpu_second, r.paper_fps, 100 * r.hand_found_fraction, r.mean_fingertips);
    j["configurations"].push_back({{"configuration", r.configuration}, {"frames", r.frames}, {"seconds", r.seconds},
                                   {"frames_per_second", r.frames_per_second},
                                   {"thread_cpu_seconds", r.cpu_seconds},
                                   {"frames_per_thread_cpu_second", r.frames_per_cpu_second},
                                   {"paper_frames_per_second", r.paper_fps},
                                   {"hand_found_fraction", r.hand_found_fraction},
                                   {"mean_fingertips_per_frame", r.mean_fingertips}});
  }
  return j;
}

}  // namespace hf::predict
