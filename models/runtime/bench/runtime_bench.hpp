#pragma once
// hf-export bench: what the runtime file costs and gains against the HDF5 model and the toolchain,
// measured on this machine. Order: export the model to a temporary runtime file, time loading each
// (best of the repeats), then label the same frames on one thread with the toolchain's predictor
// (as hf-predict runs it) and with the runtime reader, first once to count the frames whose labels
// agree and the largest joint difference, then timed, best pass of the repeats; report the
// load average beside the times.
#include <filesystem>
#include <string>

namespace hf::runtime {

struct RuntimeBenchSettings {
  std::string model, pack, json;
  int frames = 50;
  int repeats = 3;
};

// The report as text (and written as JSON to settings.json when set).
std::string run_runtime_bench(const RuntimeBenchSettings& settings);

}  // namespace hf::runtime
