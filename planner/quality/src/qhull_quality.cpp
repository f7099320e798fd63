// Qhull reference for epsilon and volume (see the header).
#include "planner/quality/qhull_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace planner::quality {

QhullQuality::QhullQuality() : quiet_(std::fopen("/dev/null", "w")) {}

QhullQuality::~QhullQuality() {
  if (quiet_ != nullptr) {
    std::fclose(quiet_);
  }
}

QualityResult QhullQuality::epsilon_and_volume(std::span<const double> coordinates, int dimension) {
  return hull(coordinates, dimension, true);
}

QualityResult QhullQuality::epsilon(std::span<const double> coordinates, int dimension) {
  return hull(coordinates, dimension, false);
}

QualityResult QhullQuality::hull(std::span<const double> coordinates, int dimension,
                                 bool with_volume) {
  QualityResult result;
  const auto dim = static_cast<std::size_t>(dimension);
  const std::size_t count = dim == 0 ? 0 : coordinates.size() / dim;
  if (count < dim + 1) {
    result.status = QualityStatus::not_full_dimensional;
    return result;
  }
  for (const double value : coordinates) {
    if (!std::isfinite(value)) {
      result.status = QualityStatus::invalid_input;
      return result;
    }
  }
  // Qhull may write into the point array (it does not with these options, but
  // its API takes a non-const pointer), so hand it a copy.
  scratch_.assign(coordinates.begin(), coordinates.end());
  // Default options: exact pre-merge of coplanar facets (Qx in 5-D and up),
  // no joggle, so facet planes are the true hull planes up to rounding.
  // qh_new_qhull takes a writable string.
  std::array<char, 64> options{};
  const std::string_view chosen = with_volume ? kDefaultOptions : kEpsilonOnlyOptions;
  std::copy(chosen.begin(), chosen.end(), options.begin());
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, quiet_);
  const int exit_code = qh_new_qhull(qh, dimension, static_cast<int>(count), scratch_.data(), False,
                                     options.data(), nullptr, quiet_);
  if (exit_code != 0) {
    result.status = QualityStatus::not_full_dimensional;
  } else {
    double nearest = std::numeric_limits<double>::infinity();
    facetT* facet = nullptr;
    FORALLfacets {
      // Qhull planes: normal . x + offset = 0, normal outward; the origin's
      // distance inside is -offset.
      nearest = std::min(nearest, -facet->offset);
    }
    result.epsilon = nearest > 0.0 ? nearest : 0.0;
    if (with_volume) {
      qh_getarea(qh, qh->facet_list);
      result.volume = qh->totvol;
    } else {
      result.volume = std::numeric_limits<double>::quiet_NaN();
    }
    result.status = QualityStatus::ok;
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0;
  int total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  return result;
}

}  // namespace planner::quality
