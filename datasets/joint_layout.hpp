#pragma once
// Named joints with parents, joint positions with per-joint validity, and linear mappings
// between layouts.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hf::datasets {

class JointLayout {
 public:
  JointLayout() = default;
  // parents[i] is the index of joint i's parent, -1 for a root; the parent graph is a forest.
  JointLayout(std::string name, std::vector<std::string> joint_names, std::vector<int> parents);

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(names_.size()); }
  const std::string& joint_name(int i) const { return names_.at(i); }
  const std::vector<std::string>& joint_names() const { return names_; }
  int parent(int i) const { return parents_.at(i); }
  const std::vector<int>& parents() const { return parents_; }
  // Index of a joint by name, -1 when absent.
  int find(std::string_view joint_name) const;
  // Index of a joint by name; throws hf::core::Error naming the layout when absent.
  int index(std::string_view joint_name) const;
  bool operator==(const JointLayout& o) const { return name_ == o.name_ && names_ == o.names_ && parents_ == o.parents_; }

 private:
  std::string name_;
  std::vector<std::string> names_;
  std::vector<int> parents_;
};

// Joint positions in xyz millimetres with a validity flag per joint.
struct JointPositions {
  Eigen::Matrix3Xd xyz_mm;
  std::vector<std::uint8_t> valid;

  JointPositions() = default;
  explicit JointPositions(int n) : xyz_mm(Eigen::Matrix3Xd::Zero(3, n)), valid(n, 0) {}
  int size() const { return static_cast<int>(xyz_mm.cols()); }
  int valid_count() const;
  void set(int i, const Eigen::Vector3d& p) {
    xyz_mm.col(i) = p;
    valid[i] = 1;
  }
};

// Each target joint is an affine combination of source joints (weights sum to 1). A target
// joint with no terms has no counterpart and comes out invalid; a target joint is valid when
// every source joint it uses is valid.
class JointMapping {
 public:
  using Terms = std::vector<std::pair<int, double>>;
  JointMapping() = default;
  JointMapping(std::string from, std::string to, int source_size, std::vector<Terms> rows);

  const std::string& from() const { return from_; }
  const std::string& to() const { return to_; }
  int source_size() const { return source_size_; }
  int target_size() const { return static_cast<int>(rows_.size()); }
  const Terms& terms(int target) const { return rows_.at(target); }
  // True when target joint i is a plain copy of one source joint.
  bool is_copy(int target) const;

  JointPositions apply(const JointPositions& source) const;
  // this: A -> B, next: B -> C; gives A -> C.
  JointMapping then(const JointMapping& next) const;

 private:
  std::string from_, to_;
  int source_size_ = 0;
  std::vector<Terms> rows_;
};

}  // namespace hf::datasets
