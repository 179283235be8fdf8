#pragma once
// The message of the hf::core::Error that `f` throws, or "" when it throws none: the dataset tests check
// that every bad input gives a one-line error naming the file.
#include "datasets/core/error.hpp"

#include <string>

namespace hf::datasets::test {

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace hf::datasets::test
