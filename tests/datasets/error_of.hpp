#pragma once
// The message of the hf::Error that `f` throws, or "" when it throws none: the dataset tests check
// that every bad input gives a one-line error naming the file.
#include "datasets/core/error.hpp"

#include <string>

namespace hf::test {

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace hf::test
