#include "models/retrieval/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>

namespace hf::retrieval {

LmResult levenberg_marquardt(const ResidualFunction& f, Eigen::VectorXd x0, int max_iterations, double lambda) {
  LmResult out;
  Eigen::VectorXd r, r_try;
  Eigen::MatrixXd J, J_try;
  f(x0, r, J);
  double cost = 0.5 * r.squaredNorm();
  out.initial_cost = cost;
  for (int it = 0; it < max_iterations; ++it) {
    ++out.iterations;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    if (g.norm() < 1e-12) break;
    Eigen::MatrixXd A = JtJ;
    A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-9).matrix();
    const Eigen::VectorXd step = A.ldlt().solve(-g);
    const Eigen::VectorXd x_try = x0 + step;
    f(x_try, r_try, J_try);
    const double cost_try = 0.5 * r_try.squaredNorm();
    if (cost_try < cost) {
      x0 = x_try, r.swap(r_try), J.swap(J_try), cost = cost_try;
      lambda = std::max(lambda / 10, 1e-12);
      ++out.accepted_steps;
    } else {
      lambda = std::min(lambda * 10, 1e12);
    }
  }
  out.x = std::move(x0);
  out.final_cost = cost;
  return out;
}

}  // namespace hf::retrieval
