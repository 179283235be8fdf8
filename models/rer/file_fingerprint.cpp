#include "models/rer/file_fingerprint.hpp"

#include "datasets/core/error.hpp"

#include <array>
#include <cstdint>
#include <fmt/format.h>
#include <fstream>

namespace hf::rer {

std::string file_fingerprint_fnv1a(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error(fmt::format("{}: cannot be read for its fingerprint", path.string()));
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), buffer.size());
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)])) * 0x100000001b3ull;
  }
  if (in.bad()) throw core::Error(fmt::format("{}: read error while fingerprinting", path.string()));
  return fmt::format("{:016x}", h);
}

}  // namespace hf::rer
