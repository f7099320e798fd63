// Lawson-Hanson NNLS (see nonnegative_least_squares.hpp).
#include "planner/quality/nonnegative_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::quality {

NonNegativeLeastSquares::NonNegativeLeastSquares(std::size_t max_rows, std::size_t max_cols)
    : A_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(max_rows),
                               static_cast<Eigen::Index>(max_cols))),
      b_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(max_rows))),
      gram_(static_cast<Eigen::Index>(max_cols), static_cast<Eigen::Index>(max_cols)),
      atb_(static_cast<Eigen::Index>(max_cols)),
      factor_(static_cast<Eigen::Index>(max_cols), static_cast<Eigen::Index>(max_cols)),
      x_(static_cast<Eigen::Index>(max_cols)),
      z_(static_cast<Eigen::Index>(max_cols)),
      w_(static_cast<Eigen::Index>(max_cols)),
      work_(static_cast<Eigen::Index>(max_cols)),
      residual_(static_cast<Eigen::Index>(max_rows)) {
  passive_.reserve(max_cols);
  in_passive_.assign(max_cols, 0);
}

bool NonNegativeLeastSquares::solve_passive() noexcept {
  const std::size_t p = passive_.size();
  // Cholesky of G_PP, lower triangle, in factor_ (p is at most the rank of
  // A, a few dozen: a hand-written loop on the preallocated block).
  double largest_diagonal = 0.0;
  for (std::size_t i = 0; i < p; ++i) {
    largest_diagonal = std::max(largest_diagonal, gram_(passive_[i], passive_[i]));
  }
  const double pivot_floor = 1e-12 * std::max(largest_diagonal, 1e-300);
  for (std::size_t i = 0; i < p; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    for (std::size_t j = 0; j <= i; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      double sum = gram_(passive_[i], passive_[j]);
      for (std::size_t k = 0; k < j; ++k) {
        sum -=
            factor_(ii, static_cast<Eigen::Index>(k)) * factor_(jj, static_cast<Eigen::Index>(k));
      }
      if (i == j) {
        if (sum <= pivot_floor) {
          return false;
        }
        factor_(ii, ii) = std::sqrt(sum);
      } else {
        factor_(ii, jj) = sum / factor_(jj, jj);
      }
    }
  }
  // Forward then back substitution into work_, scattered into z_.
  for (std::size_t i = 0; i < p; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    double sum = atb_(passive_[i]);
    for (std::size_t k = 0; k < i; ++k) {
      sum -= factor_(ii, static_cast<Eigen::Index>(k)) * work_(static_cast<Eigen::Index>(k));
    }
    work_(ii) = sum / factor_(ii, ii);
  }
  for (std::size_t r = p; r-- > 0;) {
    const auto ii = static_cast<Eigen::Index>(r);
    double sum = work_(ii);
    for (std::size_t k = r + 1; k < p; ++k) {
      sum -= factor_(static_cast<Eigen::Index>(k), ii) * work_(static_cast<Eigen::Index>(k));
    }
    work_(ii) = sum / factor_(ii, ii);
  }
  z_.head(static_cast<Eigen::Index>(cols_)).setZero();
  for (std::size_t i = 0; i < p; ++i) {
    z_(passive_[i]) = work_(static_cast<Eigen::Index>(i));
  }
  return true;
}

double NonNegativeLeastSquares::solve(std::size_t rows, std::size_t cols,
                                      std::size_t max_iterations) noexcept {
  cols_ = cols;
  if (cols == 0) {
    return b_.head(static_cast<Eigen::Index>(rows)).norm();
  }
  const auto m = static_cast<Eigen::Index>(rows);
  const auto n = static_cast<Eigen::Index>(cols);
  const auto A = A_.topLeftCorner(m, n);
  const auto b = b_.head(m);
  gram_.topLeftCorner(n, n).noalias() = A.transpose() * A;
  atb_.head(n).noalias() = A.transpose() * b;
  x_.head(n).setZero();
  passive_.clear();
  std::fill(in_passive_.begin(), in_passive_.begin() + static_cast<std::ptrdiff_t>(cols), 0);
  const double scale = std::max(atb_.head(n).cwiseAbs().maxCoeff(), 1e-300);
  const double tolerance = 1e-10 * scale;
  const std::size_t iterations = max_iterations > 0 ? max_iterations : 3 * cols + 10;
  for (std::size_t iteration = 0; iteration < iterations; ++iteration) {
    // The gradient of -||A x - b||^2 / 2: positive entries outside P could
    // still lower the residual.
    w_.head(n) = atb_.head(n);
    w_.head(n).noalias() -= gram_.topLeftCorner(n, n) * x_.head(n);
    int best = -1;
    double best_w = tolerance;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (in_passive_[static_cast<std::size_t>(j)] == 0 && w_(j) > best_w) {
        best_w = w_(j);
        best = static_cast<int>(j);
      }
    }
    if (best < 0) {
      break;  // Kuhn-Tucker conditions hold: x is optimal
    }
    passive_.push_back(best);  // within the reserve: at most cols entries
    in_passive_[static_cast<std::size_t>(best)] = 1;
    bool moved = false;
    for (std::size_t inner = 0; inner < cols + 1; ++inner) {
      if (!solve_passive()) {
        // The new column is dependent on P in floating point: drop it and
        // stop, keeping the best point so far.
        in_passive_[static_cast<std::size_t>(passive_.back())] = 0;
        passive_.pop_back();
        iteration = iterations;
        break;
      }
      double step = 1.0;
      bool feasible = true;
      for (const int j : passive_) {
        if (z_(j) <= 0.0) {
          feasible = false;
          const double denominator = x_(j) - z_(j);
          if (denominator > 0.0) {
            step = std::min(step, x_(j) / denominator);
          } else {
            step = 0.0;
          }
        }
      }
      if (feasible) {
        x_.head(n) = z_.head(n);
        moved = true;
        break;
      }
      x_.head(n) += step * (z_.head(n) - x_.head(n));
      // Columns that reached zero leave P.
      std::size_t kept = 0;
      for (const int j : passive_) {
        if (x_(j) > 1e-14 * scale) {
          passive_[kept++] = j;
        } else {
          x_(j) = 0.0;
          in_passive_[static_cast<std::size_t>(j)] = 0;
        }
      }
      passive_.resize(kept);  // shrinking: no allocation
      moved = true;
    }
    if (!moved) {
      break;
    }
  }
  residual_.head(m) = -b;
  residual_.head(m).noalias() += A * x_.head(n);
  return residual_.head(m).norm();
}

}  // namespace planner::quality
