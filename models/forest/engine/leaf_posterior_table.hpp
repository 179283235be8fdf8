#pragma once
// The class posteriors P_t(c | leaf) of every leaf of a forest (the terms of Eq. 4 of Shotton et
// al.), held sparsely and exactly. A leaf of a deep tree has seen few classes (2-3 of 17 on the
// demo forests), and many leaves have seen the same ones in the same proportions (every pure leaf
// of class c has the row e_c), so a leaf is a span of (class, probability) entries of the classes
// with P > 0, and leaves with identical rows share one span: 4 bytes per leaf plus 5 per distinct
// entry instead of 4 x class_count per leaf. The probabilities are the dense row's floats, bit for
// bit; the classes left out are those with P = 0, and adding +0 to a sum of non-negative floats
// does not change it, so add_to gives every posterior the bits of the dense accumulation.
#include "datasets/core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace hf::forest {

class LeafPosteriorTable {
 public:
  LeafPosteriorTable() = default;

  // From dense rows [leaves][class_count] (the trainer's output, the model file's dataset).
  LeafPosteriorTable(const std::vector<float>& dense, int class_count) : class_count_(class_count) {
    if (class_count < 1 || class_count > kMaxClasses)
      throw core::Error("leaf posterior table: class count " + std::to_string(class_count) + " outside 1.." +
                  std::to_string(kMaxClasses));
    const std::size_t C = static_cast<std::size_t>(class_count), L = dense.size() / C;
    if (L * C != dense.size())
      throw core::Error("leaf posterior table: " + std::to_string(dense.size()) + " values are not rows of " + std::to_string(C));
    span_.reserve(L);
    std::unordered_map<std::string, std::uint32_t> seen;  // a row's entries as bytes -> its span
    std::string key;
    for (std::size_t l = 0; l < L; ++l) {
      key.clear();
      for (std::size_t c = 0; c < C; ++c) {
        const float p = dense[l * C + c];
        if (p == 0.0f) continue;
        key.push_back(static_cast<char>(c));
        key.append(reinterpret_cast<const char*>(&p), sizeof p);
      }
      const std::size_t count = key.size() / (1 + sizeof(float));
      const auto [it, fresh] = seen.try_emplace(key, static_cast<std::uint32_t>(class_.size() << kCountBits | count));
      if (fresh) {
        if (class_.size() + count > kMaxEntries) throw core::Error("leaf posterior table: more than 2^26 distinct entries");
        for (std::size_t k = 0; k < key.size(); k += 1 + sizeof(float)) {
          float p;
          std::memcpy(&p, key.data() + k + 1, sizeof p);
          class_.push_back(static_cast<std::uint8_t>(key[k]));
          probability_.push_back(p);
        }
      }
      span_.push_back(it->second);
    }
    class_.shrink_to_fit();
    probability_.shrink_to_fit();
  }

  std::size_t leaf_count() const { return span_.size(); }
  int class_count() const { return class_count_; }

  // out[c] += P(c | leaf) for the classes with P > 0, in ascending class order.
  void add_to(std::int32_t leaf, float* out) const {
    const std::uint32_t s = span_[static_cast<std::size_t>(leaf)];
    const std::size_t begin = s >> kCountBits, end = begin + (s & kCountMask);
    for (std::size_t k = begin; k < end; ++k) out[class_[k]] += probability_[k];
  }
  // out[c] = P(c | leaf) for every class: the dense row.
  void row(std::int32_t leaf, float* out) const {
    for (int c = 0; c < class_count_; ++c) out[c] = 0.0f;
    add_to(leaf, out);  // 0 + p = p exactly
  }
  // The dense rows [leaves][class_count] this table was built from.
  std::vector<float> dense() const {
    std::vector<float> d(span_.size() * static_cast<std::size_t>(class_count_));
    for (std::size_t l = 0; l < span_.size(); ++l) row(static_cast<std::int32_t>(l), d.data() + l * class_count_);
    return d;
  }

  std::size_t entry_count() const { return class_.size(); }
  std::size_t memory_bytes() const {
    return span_.capacity() * sizeof(std::uint32_t) + probability_.capacity() * sizeof(float) + class_.capacity();
  }
  bool operator==(const LeafPosteriorTable&) const = default;

 private:
  static constexpr int kMaxClasses = 32;  // ClassHistogram::kMaxClasses
  static constexpr int kCountBits = 6;    // an entry count 0..32
  static constexpr std::uint32_t kCountMask = (1u << kCountBits) - 1;
  static constexpr std::size_t kMaxEntries = std::size_t{1} << (32 - kCountBits);

  int class_count_ = 0;
  std::vector<std::uint32_t> span_;     // per leaf: first entry << kCountBits | entry count
  std::vector<std::uint8_t> class_;     // per entry: the class
  std::vector<float> probability_;      // per entry: P(class | leaf) > 0
};

}  // namespace hf::forest
