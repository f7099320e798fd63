// The reference epsilon and volume: the whole convex hull from Qhull's
// re-entrant library (libqhull_r, one qhT per call, no global lock, no log
// file). Allocates per call; for tests, benchmarks and off-line tools only.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdio>
#include <span>
#include <vector>

#include "planner/quality/quality_result.hpp"

namespace planner::quality {

class QhullQuality {
 public:
  QhullQuality();
  ~QhullQuality();
  QhullQuality(const QhullQuality&) = delete;
  QhullQuality& operator=(const QhullQuality&) = delete;

  // Hull of `count` points of `dimension` coordinates each (row after row).
  // epsilon = min over facets of the origin's distance inside the facet
  // plane, 0 if any facet has the origin outside; volume = Qhull's totvol.
  // Qhull failure (flat or degenerate input) gives not_full_dimensional.
  QualityResult epsilon_and_volume(std::span<const double> coordinates, int dimension);

  template <int D>
  QualityResult epsilon_and_volume(std::span<const Eigen::Matrix<double, D, 1>> points) {
    coordinates_.resize(points.size() * D);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int k = 0; k < D; ++k) {
        coordinates_[i * D + static_cast<std::size_t>(k)] = points[i][k];
      }
    }
    return epsilon_and_volume(coordinates_, D);
  }

 private:
  std::FILE* quiet_ = nullptr;  // /dev/null for Qhull's error messages
  std::vector<double> coordinates_;
  std::vector<double> scratch_;
};

}  // namespace planner::quality
