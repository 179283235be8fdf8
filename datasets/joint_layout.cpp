#include "datasets/joint_layout.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace hf::datasets {

JointLayout::JointLayout(std::string name, std::vector<std::string> joint_names, std::vector<int> parents)
    : name_(std::move(name)), names_(std::move(joint_names)), parents_(std::move(parents)) {
  if (names_.size() != parents_.size())
    throw core::Error(fmt::format("joint layout '{}': {} names but {} parents", name_, names_.size(), parents_.size()));
  for (int i = 0; i < size(); ++i) {
    if (parents_[i] < -1 || parents_[i] >= size() || parents_[i] == i)
      throw core::Error(fmt::format("joint layout '{}': joint '{}' has parent {}", name_, names_[i], parents_[i]));
    int steps = 0;  // every chain must reach a root: no cycles
    for (int p = parents_[i]; p >= 0; p = parents_[p])
      if (++steps > size()) throw core::Error(fmt::format("joint layout '{}': joint '{}' is on a parent cycle", name_, names_[i]));
  }
}

int JointLayout::find(std::string_view joint_name) const {
  const auto it = std::find(names_.begin(), names_.end(), joint_name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

int JointLayout::index(std::string_view joint_name) const {
  const int i = find(joint_name);
  if (i < 0) throw core::Error(fmt::format("joint layout '{}' has no joint '{}'", name_, joint_name));
  return i;
}

int JointPositions::valid_count() const {
  return static_cast<int>(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

JointMapping::JointMapping(std::string from, std::string to, int source_size, std::vector<Terms> rows)
    : from_(std::move(from)), to_(std::move(to)), source_size_(source_size), rows_(std::move(rows)) {
  for (std::size_t t = 0; t < rows_.size(); ++t) {
    double sum = 0.0;
    for (const auto& [s, w] : rows_[t]) {
      if (s < 0 || s >= source_size_)
        throw core::Error(fmt::format("joint mapping {} -> {}: target {} uses source joint {} of {}", from_, to_, t, s,
                                source_size_));
      sum += w;
    }
    if (!rows_[t].empty() && std::abs(sum - 1.0) > 1e-9)
      throw core::Error(fmt::format("joint mapping {} -> {}: weights of target {} sum to {}, not 1", from_, to_, t, sum));
  }
}

bool JointMapping::is_copy(int target) const {
  const Terms& r = rows_.at(target);
  return r.size() == 1 && r[0].second == 1.0;
}

JointPositions JointMapping::apply(const JointPositions& source) const {
  if (source.size() != source_size_)
    throw core::Error(fmt::format("joint mapping {} -> {} expects {} joints, got {}", from_, to_, source_size_, source.size()));
  JointPositions out(target_size());
  for (int t = 0; t < target_size(); ++t) {
    const Terms& r = rows_[t];
    if (r.empty()) continue;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    bool ok = true;
    for (const auto& [s, w] : r) {
      ok = ok && source.valid[s];
      p += w * source.xyz_mm.col(s);
    }
    out.xyz_mm.col(t) = p;
    out.valid[t] = ok ? 1 : 0;
  }
  return out;
}

JointMapping JointMapping::then(const JointMapping& next) const {
  if (next.source_size_ != target_size())
    throw core::Error(fmt::format("cannot chain joint mapping {} -> {} with {} -> {}", from_, to_, next.from_, next.to_));
  std::vector<Terms> rows(next.target_size());
  for (int c = 0; c < next.target_size(); ++c) {
    std::map<int, double> acc;
    bool defined = !next.rows_[c].empty();
    for (const auto& [b, wb] : next.rows_[c]) {
      if (rows_[b].empty()) defined = false;
      for (const auto& [a, wa] : rows_[b]) acc[a] += wb * wa;
    }
    if (!defined) continue;
    for (const auto& [a, w] : acc)
      if (std::abs(w) > 1e-12) rows[c].emplace_back(a, w);
  }
  return {from_, next.to_, source_size_, std::move(rows)};
}

}  // namespace hf::datasets
