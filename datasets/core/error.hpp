#pragma once
// One exception type for every user-facing failure. Its message is a single line that names the
// file (and line, field or variable) at fault; executables print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace hf::core {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace hf::core
