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

  // Epsilon alone (volume NaN) from the same exact hull with Qhull's
  // fastest options that keep it exact: no facet areas or volume, and no
  // end-of-run work that only serves output (kEpsilonOnlyOptions). The
  // facet planes, hence epsilon, are those of epsilon_and_volume.
  QualityResult epsilon(std::span<const double> coordinates, int dimension);

  template <int D>
  QualityResult epsilon_and_volume(std::span<const Eigen::Matrix<double, D, 1>> points) {
    return epsilon_and_volume(flatten(points), D);
  }
  template <int D>
  QualityResult epsilon(std::span<const Eigen::Matrix<double, D, 1>> points) {
    return epsilon(flatten(points), D);
  }

  // Qhull options of epsilon_and_volume and of epsilon. Q5 skips the final
  // check of outer planes against every point, Q3 the merging of redundant
  // vertices; neither moves a facet plane, and joggle (QJ) or no pre-merge
  // (Q0) would. On the bench's 16 grasps (callgrind): 431 M instructions with
  // the volume, 355 M without, 326 M with Q3 Q5 (Q4, Q8 gained nothing).
  static constexpr char kDefaultOptions[] = "qhull";
  static constexpr char kEpsilonOnlyOptions[] = "qhull Q3 Q5";

 private:
  QualityResult hull(std::span<const double> coordinates, int dimension, bool with_volume);
  template <int D>
  std::span<const double> flatten(std::span<const Eigen::Matrix<double, D, 1>> points) {
    coordinates_.resize(points.size() * D);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int k = 0; k < D; ++k) {
        coordinates_[i * D + static_cast<std::size_t>(k)] = points[i][k];
      }
    }
    return coordinates_;
  }

  std::FILE* quiet_ = nullptr;  // /dev/null for Qhull's error messages
  std::vector<double> coordinates_;
  std::vector<double> scratch_;
};

}  // namespace planner::quality
