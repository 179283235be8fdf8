#pragma once
// Aᵀ B for the cascade's large products, computed by column blocks of B in an OpenMP loop. Each
// block is one Eigen product inside the parallel region (where Eigen does not thread), over all of
// A's rows at once, so every entry is summed in the same order on any number of threads: the same
// seed gives the same model bytes however many threads train it.
#include <Eigen/Core>

namespace hf::rer {

Eigen::MatrixXd transpose_times(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace hf::rer
