#pragma once
// The temporary files of outputs being written (`<out>.tmp`), so that an interrupted run leaves
// none: remove_live_temporaries_on_signal() installs SIGINT/SIGTERM/SIGHUP handlers that unlink
// every registered path and then die of the signal as before. The registry is a fixed table of
// atomic slots, because a signal handler may neither lock nor allocate.
#include <filesystem>

namespace hf::core {

// Registers `path` for its lifetime (when the table is full, the file is simply not registered).
class LiveTemporary {
 public:
  explicit LiveTemporary(const std::filesystem::path& path);
  ~LiveTemporary();
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;

 private:
  int slot_ = -1;
};

void remove_live_temporaries_on_signal();

}  // namespace hf::core
