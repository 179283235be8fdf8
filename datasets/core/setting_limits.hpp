#pragma once
// Bounds of the settings that several tools share (issue 14): wide enough for any real run, narrow
// enough that a typo or a wrapped negative number fails at parse time instead of writing for hours or
// allocating gigabytes. A flag and a TOML key that set the same thing use the same bound.
#include <cstddef>
#include <cstdint>
#include <limits>

namespace hf::core {

// OpenMP threads: every thread holds its own scratch (renderers, ray packets, chunk buffers), so a
// typo like 100000 threads allocates gigabytes before any work; no machine this runs on has more
// than 1024 hardware threads.
inline constexpr int kMaxThreads = 1024;

// Frames of one run (synthesised, converted, relabelled, benchmarked): ten million is over ten times
// the largest benchmark set (ICVL's training set with its in-plane rotations) and still a bound a
// 16-bit VGA pack of it (about 6 TB) makes absurd; beyond it is a typo.
inline constexpr std::size_t kMaxFrames = 10'000'000;

// Seeds go into HDF5 provenance as int64 and into TOML as int64: the non-negative int64 range.
inline constexpr std::uint64_t kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

}  // namespace hf::core
