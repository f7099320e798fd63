// NNLS against an independent solution: every subset of columns solved as
// an unconstrained least-squares problem (Eigen's QR), the best one whose
// solution is non-negative is the NNLS optimum (the optimum's support is
// one of them). Small random problems, so the enumeration is exact.
#include "planner/quality/nonnegative_least_squares.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <limits>
#include <random>

#include "test_support/allocation_counter.hpp"

namespace {

using planner::quality::NonNegativeLeastSquares;

double brute_force_residual(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const auto n = A.cols();
  double best = b.norm();  // the empty support: x = 0
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (mask & (1 << j)) {
        columns.push_back(j);
      }
    }
    Eigen::MatrixXd sub(A.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      sub.col(static_cast<Eigen::Index>(k)) = A.col(columns[k]);
    }
    const Eigen::VectorXd z = sub.colPivHouseholderQr().solve(b);
    if (z.minCoeff() < -1e-12) {
      continue;
    }
    best = std::min(best, (sub * z - b).norm());
  }
  return best;
}

TEST(NonNegativeLeastSquares, MatchesTheBestNonNegativeSubsetSolutionOnRandomProblems) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> size(1, 7);
  NonNegativeLeastSquares solver(8, 8);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = size(random);
    const int cols = size(random);
    Eigen::MatrixXd A(rows, cols);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
      b(i) = normal(random);
      for (int j = 0; j < cols; ++j) {
        A(i, j) = normal(random);
      }
    }
    solver.matrix().topLeftCorner(rows, cols) = A;
    solver.rhs().head(rows) = b;
    const double residual =
        solver.solve(static_cast<std::size_t>(rows), static_cast<std::size_t>(cols));
    const Eigen::VectorXd x = solver.solution().head(cols);
    SCOPED_TRACE(trial);
    EXPECT_GE(x.minCoeff(), 0.0);
    EXPECT_NEAR(residual, (A * x - b).norm(), 1e-9);
    EXPECT_NEAR(residual, brute_force_residual(A, b), 1e-7);
  }
}

TEST(NonNegativeLeastSquares, AFeasibleSystemHasZeroResidualAndAnInfeasibleOneDoesNot) {
  NonNegativeLeastSquares solver(2, 3);
  // x >= 0 with x0 + x2 = 1, x1 - x2 = 0.5: feasible.
  solver.matrix().topLeftCorner(2, 3) << 1, 0, 1, 0, 1, -1;
  solver.rhs().head(2) << 1, 0.5;
  EXPECT_LT(solver.solve(2, 3), 1e-12);
  // x0 + x1 = -1 with x >= 0: the best is x = 0, residual 1 (and the
  // second row 0 = 0).
  solver.matrix().topLeftCorner(2, 2) << 1, 1, 0, 0;
  solver.rhs().head(2) << -1, 0;
  EXPECT_NEAR(solver.solve(2, 2), 1.0, 1e-12);
  EXPECT_EQ(solver.solution()(0), 0.0);
}

TEST(NonNegativeLeastSquares, SolvesWithoutAllocating) {
  NonNegativeLeastSquares solver(20, 60);
  std::mt19937_64 random(9);
  std::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < 20; ++i) {
    solver.rhs()(i) = normal(random);
    for (Eigen::Index j = 0; j < 60; ++j) {
      solver.matrix()(i, j) = normal(random);
    }
  }
  const test_support::AllocationScope counter;
  const double residual = solver.solve(20, 60);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(residual));
}

}  // namespace
