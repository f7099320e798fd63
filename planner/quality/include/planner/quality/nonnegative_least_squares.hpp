// Non-negative least squares, min ||A x - b|| subject to x >= 0, by the
// Lawson-Hanson active-set method (Lawson & Hanson, "Solving Least Squares
// Problems", 1974, ch. 23), with the passive-set solves on the normal
// equations (Bro & de Jong's "fast NNLS" arrangement: A^T A and A^T b are
// formed once per problem).
//
// Written here rather than taken from a library because it runs inside the
// stage-2 check on a worker core, which must not allocate after
// construction (DESIGN.md section 4): GLPK and the other Debian LP/NNLS
// solvers allocate per solve, and Eigen 3.4 has no NNLS. All storage is
// sized at construction for the largest problem; solve() is
// allocation-free.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace planner::quality {

class NonNegativeLeastSquares {
 public:
  NonNegativeLeastSquares(std::size_t max_rows, std::size_t max_cols);

  std::size_t max_rows() const noexcept { return static_cast<std::size_t>(A_.rows()); }
  std::size_t max_cols() const noexcept { return static_cast<std::size_t>(A_.cols()); }

  // The problem: fill the top-left rows x cols of matrix() and the first
  // rows of rhs(), then call solve(rows, cols).
  Eigen::MatrixXd& matrix() noexcept { return A_; }
  Eigen::VectorXd& rhs() noexcept { return b_; }

  // Returns the residual norm ||A x - b|| at the solution (x in solution()).
  // Stops after max_iterations outer steps (3 * cols when 0), then returns
  // the residual of the best point reached. rows, cols within the maxima.
  double solve(std::size_t rows, std::size_t cols, std::size_t max_iterations = 0) noexcept;
  const Eigen::VectorXd& solution() const noexcept { return x_; }

 private:
  // Solves G_PP z_P = (A^T b)_P for the current passive set; false if the
  // passive columns are numerically dependent.
  bool solve_passive() noexcept;

  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::MatrixXd gram_;    // A^T A
  Eigen::VectorXd atb_;     // A^T b
  Eigen::MatrixXd factor_;  // Cholesky factor of G_PP
  Eigen::VectorXd x_, z_, w_, work_, residual_;
  std::vector<int> passive_;  // column indices in P, in insertion order
  std::vector<char> in_passive_;
  std::size_t cols_ = 0;
};

}  // namespace planner::quality
