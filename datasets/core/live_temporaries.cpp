#include "datasets/core/live_temporaries.hpp"

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace hf::core {

namespace {
constexpr int kSlots = 64;
std::array<std::atomic<char*>, kSlots> slots{};

extern "C" void remove_and_die(int signal) {
  for (auto& s : slots)
    if (const char* p = s.load()) ::unlink(p);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}
}  // namespace

LiveTemporary::LiveTemporary(const std::filesystem::path& path) {
  const std::string& s = path.native();
  char* copy = new char[s.size() + 1];
  std::memcpy(copy, s.c_str(), s.size() + 1);
  for (int i = 0; i < kSlots; ++i) {
    char* expected = nullptr;
    if (slots[i].compare_exchange_strong(expected, copy)) {
      slot_ = i;
      return;
    }
  }
  delete[] copy;
}

LiveTemporary::~LiveTemporary() {
  if (slot_ >= 0) delete[] slots[slot_].exchange(nullptr);
}

void remove_live_temporaries_on_signal() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remove_and_die);
}

}  // namespace hf::core
