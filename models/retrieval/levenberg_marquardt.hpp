#pragma once
// A small Levenberg–Marquardt solver for min_x ½‖r(x)‖² with an analytic Jacobian: the step solves
// (JᵀJ + λ diag(JᵀJ + ε)) δ = −Jᵀr; a step that lowers the cost is taken and λ shrinks tenfold,
// one that does not is refused and λ grows tenfold (Marquardt 1963). Ours rather than Eigen's
// unsupported module: a few lines, no functor boilerplate, and the same arithmetic on every build.
#include <Eigen/Core>
#include <functional>

namespace hf::retrieval {

// Fills the residuals and their Jacobian (rows: residuals, columns: x) at x.
using ResidualFunction = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian)>;

struct LmResult {
  Eigen::VectorXd x;
  double initial_cost = 0, final_cost = 0;  // ½‖r‖²
  int iterations = 0, accepted_steps = 0;
};

LmResult levenberg_marquardt(const ResidualFunction& f, Eigen::VectorXd x0, int max_iterations, double initial_lambda = 1e-3);

}  // namespace hf::retrieval
