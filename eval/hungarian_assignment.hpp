#pragma once
// Minimum-cost assignment of rows to columns (Kuhn-Munkres with potentials, O(r^2 c)), used to
// match predicted fingertips one-to-one to annotated ones when a detector's tips carry no identity.
#include <Eigen/Core>
#include <vector>

namespace hf::eval {

// cost: rows x cols with rows <= cols (every row is assigned a distinct column). Returns the
// column of each row. Throws hf::core::Error when rows > cols or a cost is not finite.
std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost);

}  // namespace hf::eval
