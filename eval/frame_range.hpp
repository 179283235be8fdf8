#pragma once
// A half-open range of ground-truth frame indices, [begin, end), written "BEGIN:END" on the command
// line. Published prediction files sometimes cover only part of a test set (DeepPrior's ICVL file
// holds test_seq_1 only, frames 0:702); the user states that explicitly instead of the evaluator
// silently truncating.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hf::eval {

struct FrameRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
  bool operator==(const FrameRange&) const = default;
  std::string to_string() const;
};

// Parses "BEGIN:END" (END exclusive; an empty END means "to the end", resolved later by
// resolve()). `where` names the flag or config field for the error message.
struct FrameRangeSpec {
  std::size_t begin = 0;
  std::optional<std::size_t> end;
  std::string to_string() const;
};
FrameRangeSpec parse_frame_range(std::string_view text, std::string_view where);

// Resolves against `frame_count` frames; throws hf::core::Error when the range does not fit.
FrameRange resolve(const FrameRangeSpec& spec, std::size_t frame_count, std::string_view where);

}  // namespace hf::eval
