#pragma once
// Frames per second of HandModelEstimator::estimate, single thread, in the paper's three
// configurations (Table 2: hand only; hand with clutter; hand with clutter and a plane it touches),
// on seeded synthetic scenes rendered beforehand so that only the estimator is timed.
#include "models/fingertip/hand_model_estimator.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::predict {

struct SpeedResult {
  std::string configuration;
  std::size_t frames = 0;
  double seconds = 0;
  double frames_per_second = 0;       // wall clock
  double cpu_seconds = 0;             // CPU time of the benchmark thread
  double frames_per_cpu_second = 0;   // frames over the thread's CPU time (less sensitive to load)
  double hand_found_fraction = 0;
  double mean_fingertips = 0;
  double paper_fps = 0;  // Table 2 of the paper, Intel i5-9600K, single thread
};

double paper_frames_per_second(const std::string& configuration);

std::vector<SpeedResult> run_speed_benchmark(const fingertip::HandModelEstimator& estimator, const datasets::Camera& camera,
                                             std::size_t frames_per_configuration, int repeats, std::uint64_t seed);

// `hf-predict bench`: the three configurations on the CVAR camera; prints the table and returns the
// same figures as JSON (with provenance; `config` is the effective configuration to record).
nlohmann::json run_speed_benchmark_report(const fingertip::HandModelEstimator& estimator, std::size_t frames_per_configuration,
                                          int repeats, std::uint64_t seed, const nlohmann::json& config);

}  // namespace hf::predict
