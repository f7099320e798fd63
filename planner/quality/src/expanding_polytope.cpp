// Expanding-polytope epsilon (see the header for the exactness and
// termination arguments). The polytope boundary is kept as a simplicial
// complex: facets of D vertices with the neighbour opposite each vertex.
#include "planner/quality/expanding_polytope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner::quality {

namespace {

// Relative tolerances, times the largest wrench norm of the call.
// Termination: the stop test h(u) - d <= tol bounds the error of epsilon.
constexpr double kTerminationTolerance = 1e-12;
// A point counts as beyond a facet only past this; smaller gaps are rounding
// and would create sliver facets with meaningless normals.
constexpr double kVisibleTolerance = 1e-12;
// A set thinner than this in some direction is flat: epsilon is then below
// the tolerance anyway, and the simplex would be too thin to orient facets.
constexpr double kFlatTolerance = 1e-11;
// Two points closer than this are the same vertex.
constexpr double kSamePointTolerance = 1e-14;

double binomial(double n, int k) {
  if (k < 0 || n < k) {
    return 0.0;
  }
  double value = 1.0;
  for (int i = 0; i < k; ++i) {
    value = value * (n - i) / (i + 1);
  }
  return value;
}

double factorial(int n) {
  double value = 1.0;
  for (int i = 2; i <= n; ++i) {
    value *= i;
  }
  return value;
}

}  // namespace

std::size_t max_facets_of_polytope(std::size_t vertex_count, int dimension) noexcept {
  const auto n = static_cast<double>(vertex_count);
  const int d = dimension;
  if (vertex_count < static_cast<std::size_t>(d) + 1) {
    return static_cast<std::size_t>(d) + 1;
  }
  // Facets of the cyclic polytope C(n, d), the maximum over simplicial spheres.
  double facets = 0.0;
  if (d % 2 == 0) {
    const int m = d / 2;
    facets = n / (n - m) * binomial(n - m, m);
  } else {
    const int m = (d - 1) / 2;
    facets = 2.0 * binomial(n - m - 1, m);
  }
  return static_cast<std::size_t>(std::ceil(facets));
}

template <int D>
ExpandingPolytope<D>::ExpandingPolytope(std::size_t max_points, std::size_t max_facets)
    : max_vertices_(std::max<std::size_t>(max_points, static_cast<std::size_t>(D + 1))),
      mask_keys_(max_vertices_ <= 64) {
  const std::size_t proven_bound = max_facets_of_polytope(max_vertices_, D);
  const std::size_t facet_capacity =
      max_facets == 0 ? proven_bound : std::clamp<std::size_t>(max_facets, D + 1, proven_bound);
  vertices_.resize(max_vertices_);
  facets_.resize(facet_capacity);
  live_offset_.resize(facet_capacity, std::numeric_limits<double>::infinity());
  free_facets_.resize(facet_capacity);
  stack_.resize(facet_capacity);
  visible_list_.resize(facet_capacity);
  horizon_.resize(facet_capacity);
  links_.resize(facet_capacity * static_cast<std::size_t>(D - 1));
  link_table_.resize(kLinkTableSize);
}

template <int D>
void ExpandingPolytope<D>::reset() noexcept {
  for (std::size_t i = 0; i < high_water_; ++i) {
    facets_[i].live = false;
    live_offset_[i] = std::numeric_limits<double>::infinity();
  }
  vertex_count_ = 0;
  free_count_ = 0;
  high_water_ = 0;
  out_of_facets_ = false;
}

template <int D>
std::int32_t ExpandingPolytope<D>::allocate_facet() noexcept {
  if (free_count_ > 0) {
    return free_facets_[--free_count_];
  }
  if (high_water_ < facets_.size()) {
    peak_facets_ = std::max(peak_facets_, high_water_ + 1);
    return static_cast<std::int32_t>(high_water_++);
  }
  out_of_facets_ = true;
  return -1;
}

template <int D>
std::int32_t ExpandingPolytope<D>::nearest_facet() const noexcept {
  // Free facets hold +infinity and live offsets are finite, so this is the
  // first live facet of least offset.
  std::int32_t best = -1;
  double best_offset = std::numeric_limits<double>::infinity();
  const double* offsets = live_offset_.data();
  for (std::size_t i = 0; i < high_water_; ++i) {
    if (offsets[i] < best_offset) {
      best_offset = offsets[i];
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

template <int D>
void ExpandingPolytope<D>::set_plane(Facet& facet, const Point& normal, double offset) noexcept {
  facet.normal = normal;
  facet.offset = offset;
  live_offset_[static_cast<std::size_t>(&facet - facets_.data())] = offset;
}

template <int D>
bool ExpandingPolytope<D>::make_facet_geometry(Facet& facet) noexcept {
  // Orthonormal basis of the facet's edge directions by modified Gram-Schmidt
  // done twice ("twice is enough"); the normal is the residual of the axis
  // least covered by that basis.
  const Point& base = vertices_[facet.vertex[0]];
  std::array<Point, D - 1> basis;
  double area = 1.0;
  for (int k = 0; k < D - 1; ++k) {
    Point edge = vertices_[facet.vertex[static_cast<std::size_t>(k) + 1]] - base;
    const double edge_norm = edge.norm();
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < k; ++j) {
        edge -= basis[static_cast<std::size_t>(j)].dot(edge) * basis[static_cast<std::size_t>(j)];
      }
    }
    const double height = edge.norm();
    if (!(height > 1e-14 * edge_norm) || !(height > 0.0)) {
      return false;
    }
    basis[static_cast<std::size_t>(k)] = edge / height;
    area *= height;
  }
  int axis = 0;
  double least_covered = std::numeric_limits<double>::infinity();
  for (int a = 0; a < D; ++a) {
    double covered = 0.0;
    for (const Point& q : basis) {
      covered += q[a] * q[a];
    }
    if (covered < least_covered) {
      least_covered = covered;
      axis = a;
    }
  }
  Point normal = Point::Unit(axis);
  for (int pass = 0; pass < 2; ++pass) {
    for (const Point& q : basis) {
      normal -= q.dot(normal) * q;
    }
  }
  normal.normalize();
  double offset = 0.0;
  for (const std::uint16_t v : facet.vertex) {
    offset += normal.dot(vertices_[v]);
  }
  offset /= D;
  if (normal.dot(interior_) > offset) {
    normal = -normal;
    offset = -offset;
  }
  if (!(offset - normal.dot(interior_) > 0.0) || !std::isfinite(offset)) {
    return false;
  }
  set_plane(facet, normal, offset);
  facet.area = area / factorial(D - 1);
  facet.exact = true;
  return true;
}

template <int D>
bool ExpandingPolytope<D>::pencil_geometry(Facet& facet, const HorizonRidge& ridge) noexcept {
  // The new facet's plane contains the ridge, as do the planes of the visible
  // facet f and the outside facet g: it is in their pencil,
  // n = dist_f n_g - dist_g n_f, the member through the apex. O(D) instead of
  // Gram-Schmidt; used only when the combination is well conditioned.
  // The nearest facet is recomputed exactly before it is trusted (search()).
  if (!use_pencil_) {
    return make_facet_geometry(facet);
  }
  const Facet& outside = facets_[static_cast<std::size_t>(ridge.outside_facet)];
  const double a = ridge.visible_distance;
  const double b = -outside.distance;
  Point normal = a * outside.normal + b * ridge.visible_normal;
  double offset = a * outside.offset + b * ridge.visible_offset;
  const double length = normal.norm();
  if (!(length > 0.25 * (std::abs(a) + std::abs(b)))) {
    return make_facet_geometry(facet);
  }
  normal /= length;
  offset /= length;
  if (!(offset - normal.dot(interior_) > 0.0)) {
    return make_facet_geometry(facet);
  }
  set_plane(facet, normal, offset);
  facet.exact = false;
  return true;
}

template <int D>
template <class Support>
bool ExpandingPolytope<D>::build_simplex(Support& support, double scale) noexcept {
  // Greedy: each new vertex is the support point, along a direction outside
  // the current affine hull, farthest from it. Every try adds one vector to
  // `accepted` or `rejected` (orthonormal together), so at most D tries.
  std::array<Point, D> accepted;
  std::array<Point, D> rejected;
  int accepted_count = 0;
  int rejected_count = 0;
  Point point;
  support(Point::Unit(0), point);
  vertices_[0] = point;
  vertex_count_ = 1;
  const Point origin_vertex = point;
  while (accepted_count < D) {
    bool found = false;
    for (int a = 0; a < D && !found; ++a) {
      Point direction = Point::Unit(a);
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < accepted_count; ++j) {
          const Point& q = accepted[static_cast<std::size_t>(j)];
          direction -= q.dot(direction) * q;
        }
        for (int j = 0; j < rejected_count; ++j) {
          const Point& q = rejected[static_cast<std::size_t>(j)];
          direction -= q.dot(direction) * q;
        }
      }
      const double length = direction.norm();
      if (length < 1e-3) {
        continue;  // this axis is (almost) inside the span already
      }
      direction /= length;
      Point plus;
      Point minus;
      const double reference = direction.dot(origin_vertex);
      const double above = support(direction, plus) - reference;
      const double below = support(-direction, minus) + reference;
      if (std::max(above, below) <= kFlatTolerance * scale) {
        rejected[static_cast<std::size_t>(rejected_count++)] = direction;
        if (accepted_count + rejected_count >= D) {
          return false;
        }
        continue;
      }
      const Point& chosen = above >= below ? plus : minus;
      Point edge = chosen - origin_vertex;
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < accepted_count; ++j) {
          const Point& q = accepted[static_cast<std::size_t>(j)];
          edge -= q.dot(edge) * q;
        }
      }
      accepted[static_cast<std::size_t>(accepted_count++)] = edge.normalized();
      vertices_[vertex_count_++] = chosen;
      found = true;
    }
    if (!found) {
      return false;
    }
  }
  interior_ = Point::Zero();
  for (std::size_t i = 0; i <= D; ++i) {
    interior_ += vertices_[i];
  }
  interior_ /= (D + 1);
  // Facet i leaves out vertex i; its neighbour opposite vertex v is facet v.
  for (int i = 0; i <= D; ++i) {
    const std::int32_t id = allocate_facet();
    Facet& facet = facets_[static_cast<std::size_t>(id)];
    int slot = 0;
    facet.vertex_mask = 0;
    for (int v = 0; v <= D; ++v) {
      if (v != i) {
        facet.vertex[static_cast<std::size_t>(slot)] = static_cast<std::uint16_t>(v);
        facet.vertex_mask |= vertex_bit(static_cast<std::uint16_t>(v));
        facet.neighbour[static_cast<std::size_t>(slot)] = v;
        ++slot;
      }
    }
    facet.live = true;
    facet.visible = false;
    facet.visit_epoch = 0;
    if (!make_facet_geometry(facet)) {
      return false;
    }
  }
  return true;
}

template <int D>
bool ExpandingPolytope<D>::add_vertex(const Point& point, std::int32_t first_visible,
                                      double visible_tol) noexcept {
  const auto apex = static_cast<std::uint16_t>(vertex_count_);
  vertices_[vertex_count_++] = point;
  if (++epoch_ == 0) {
    // Stamps wrapped (after 2^32 insertions): clear them all once.
    for (Facet& facet : facets_) {
      facet.visit_epoch = 0;
    }
    for (LinkSlot& cell : link_table_) {
      cell.epoch = 0;
    }
    epoch_ = 1;
  }
  std::size_t stack_size = 0;
  std::size_t visible_count = 0;
  std::size_t horizon_count = 0;
  {
    Facet& first = facets_[static_cast<std::size_t>(first_visible)];
    first.visit_epoch = epoch_;
    first.visible = true;
    first.distance = first.normal.dot(point) - first.offset;
    stack_[stack_size++] = first_visible;
  }
  // Each facet is classified once (visit_epoch), so the walk is bounded by
  // the live facet count; each visible-invisible pair gives one horizon ridge.
  while (stack_size > 0) {
    const std::int32_t f = stack_[--stack_size];
    visible_list_[visible_count++] = f;
    const Facet& facet = facets_[static_cast<std::size_t>(f)];
    for (std::size_t slot = 0; slot < D; ++slot) {
      const std::int32_t g = facet.neighbour[slot];
      Facet& other = facets_[static_cast<std::size_t>(g)];
      if (other.visit_epoch != epoch_) {
        other.visit_epoch = epoch_;
        other.distance = other.normal.dot(point) - other.offset;
        other.visible = other.distance > visible_tol;
        if (other.visible) {
          stack_[stack_size++] = g;
          continue;
        }
      }
      if (other.visible) {
        continue;
      }
      if (horizon_count == horizon_.size()) {
        out_of_facets_ = true;
        return false;
      }
      HorizonRidge& ridge = horizon_[horizon_count++];
      ridge.vertex = facet.vertex;
      ridge.vertex[slot] = apex;
      ridge.vertex_mask = facet.vertex_mask & ~vertex_bit(facet.vertex[slot]);
      ridge.apex_slot = static_cast<int>(slot);
      ridge.outside_facet = g;
      ridge.outside_slot = -1;
      ridge.visible_normal = facet.normal;
      ridge.visible_offset = facet.offset;
      ridge.visible_distance = facet.distance;
      // Two facets share at most one ridge, so the first match is the one.
      for (std::size_t q = 0; q < D; ++q) {
        if (other.neighbour[q] == f) {
          ridge.outside_slot = static_cast<int>(q);
          break;
        }
      }
      if (ridge.outside_slot < 0) {
        return false;  // broken adjacency: numerical failure upstream
      }
    }
  }
  for (std::size_t i = 0; i < visible_count; ++i) {
    facets_[static_cast<std::size_t>(visible_list_[i])].live = false;
    live_offset_[static_cast<std::size_t>(visible_list_[i])] =
        std::numeric_limits<double>::infinity();
    free_facets_[free_count_++] = visible_list_[i];
  }
  // The new facets meet each other across ridges through the apex; such a
  // ridge is named by the facet's other D-2 vertices, packed into a key. A
  // valid cone pairs every key exactly twice; anything else means the visible
  // region was not a disc (rounding): report instead of guessing. Small cones
  // pair through the hash table as their facets are made, large ones by
  // sorting afterwards.
  const std::size_t link_total = horizon_count * static_cast<std::size_t>(D - 1);
  const bool hash_links = link_total * 2 <= kLinkTableSize;
  // Probe only the smallest power-of-two prefix of the table at least twice
  // the key count: it stays at most half full and the probes stay in cache.
  int table_bits = 6;
  while ((std::size_t{1} << table_bits) < 2 * link_total) {
    ++table_bits;
  }
  const std::size_t table_mask = (std::size_t{1} << table_bits) - 1;
  const auto link = [this](const LinkEntry& x, const LinkEntry& y) {
    facets_[static_cast<std::size_t>(x.facet)].neighbour[static_cast<std::size_t>(x.slot)] =
        y.facet;
    facets_[static_cast<std::size_t>(y.facet)].neighbour[static_cast<std::size_t>(y.slot)] =
        x.facet;
  };
  std::size_t link_count = 0;
  std::size_t pairs = 0;
  for (std::size_t h = 0; h < horizon_count; ++h) {
    const HorizonRidge& ridge = horizon_[h];
    const std::int32_t id = allocate_facet();
    if (id < 0) {
      return false;
    }
    Facet& facet = facets_[static_cast<std::size_t>(id)];
    facet.vertex = ridge.vertex;
    facet.vertex_mask = ridge.vertex_mask | vertex_bit(apex);
    facet.neighbour[static_cast<std::size_t>(ridge.apex_slot)] = ridge.outside_facet;
    facets_[static_cast<std::size_t>(ridge.outside_facet)]
        .neighbour[static_cast<std::size_t>(ridge.outside_slot)] = id;
    facet.live = true;
    facet.visible = false;
    facet.visit_epoch = epoch_;
    if (!pencil_geometry(facet, ridge)) {
      return false;
    }
    std::array<LinkEntry, D - 1> keys;
    if (mask_keys_) {
      // The ridge's D-1 ids as a bit mask; each key clears one of them.
      for (int slot = 0, k = 0; slot < D; ++slot) {
        if (slot != ridge.apex_slot) {
          keys[static_cast<std::size_t>(k++)] =
              LinkEntry{ridge.vertex_mask &
                            ~(std::uint64_t{1} << ridge.vertex[static_cast<std::size_t>(slot)]),
                        id, slot};
        }
      }
    } else {
      // Sort the D-1 ridge ids once, with their slots; each key leaves one
      // out: prefix and suffix packings give all D-1 keys in O(D).
      constexpr int count = D - 1;
      std::array<std::uint32_t, count> sorted{};
      for (int slot = 0, k = 0; slot < D; ++slot) {
        if (slot != ridge.apex_slot) {
          sorted[static_cast<std::size_t>(k++)] =
              (static_cast<std::uint32_t>(ridge.vertex[static_cast<std::size_t>(slot)]) << 8) |
              static_cast<std::uint32_t>(slot);
        }
      }
      for (int i = 1; i < count; ++i) {
        const std::uint32_t value = sorted[static_cast<std::size_t>(i)];
        int j = i;
        for (; j > 0 && sorted[static_cast<std::size_t>(j - 1)] > value; --j) {
          sorted[static_cast<std::size_t>(j)] = sorted[static_cast<std::size_t>(j - 1)];
        }
        sorted[static_cast<std::size_t>(j)] = value;
      }
      // suffix[i] packs ids i..count-1, prefix ids 0..skip-1, first id highest.
      std::array<std::uint64_t, count + 1> suffix{};
      for (int i = count - 1; i >= 1; --i) {
        suffix[static_cast<std::size_t>(i)] =
            (static_cast<std::uint64_t>(sorted[static_cast<std::size_t>(i)] >> 8)
             << (16 * (count - 1 - i))) |
            suffix[static_cast<std::size_t>(i) + 1];
      }
      std::uint64_t prefix = 0;
      for (int skip = 0; skip < count; ++skip) {
        // (A shift by 64 is undefined: the first key is the suffix alone.)
        const std::uint64_t key = skip == 0 ? suffix[1]
                                            : (prefix << (16 * (count - 1 - skip))) |
                                                  suffix[static_cast<std::size_t>(skip) + 1];
        keys[static_cast<std::size_t>(skip)] =
            LinkEntry{key, id, static_cast<int>(sorted[static_cast<std::size_t>(skip)] & 0xffu)};
        prefix = (prefix << 16) | (sorted[static_cast<std::size_t>(skip)] >> 8);
      }
    }
    if (!hash_links) {
      for (const LinkEntry& entry : keys) {
        links_[link_count++] = entry;
      }
      continue;
    }
    for (const LinkEntry& entry : keys) {
      // Linear probing in a table at most half full: ends within its size.
      std::size_t slot =
          static_cast<std::size_t>((entry.key * 0x9E3779B97F4A7C15ull) >> (64 - table_bits));
      for (std::size_t probe = 0;; ++probe, slot = (slot + 1) & table_mask) {
        if (probe > table_mask) {
          return false;
        }
        LinkSlot& cell = link_table_[slot];
        if (cell.epoch != epoch_) {
          cell = LinkSlot{entry, epoch_, false};
          break;
        }
        if (cell.entry.key == entry.key) {
          if (cell.paired) {
            return false;  // a third facet on the same ridge
          }
          link(cell.entry, entry);
          cell.paired = true;
          ++pairs;
          break;
        }
      }
    }
  }
  if (hash_links) {
    return 2 * pairs == link_total;
  }
  std::sort(links_.begin(), links_.begin() + static_cast<std::ptrdiff_t>(link_count),
            [](const LinkEntry& x, const LinkEntry& y) { return x.key < y.key; });
  for (std::size_t i = 0; i < link_count; i += 2) {
    if (i + 1 >= link_count || links_[i].key != links_[i + 1].key ||
        (i + 2 < link_count && links_[i + 2].key == links_[i].key)) {
      return false;
    }
    link(links_[i], links_[i + 1]);
  }
  return true;
}

template <int D>
template <class Support>
QualityResult ExpandingPolytope<D>::search(Support& support, double scale) noexcept {
  QualityResult result;
  result.volume = std::numeric_limits<double>::quiet_NaN();
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    result.status = QualityStatus::not_full_dimensional;
    result.volume = 0.0;
    return result;
  }
  if (!build_simplex(support, scale)) {
    result.status = QualityStatus::not_full_dimensional;
    result.volume = 0.0;
    return result;
  }
  const double termination_tol = kTerminationTolerance * scale;
  const double visible_tol = kVisibleTolerance * scale;
  const double same_point_tol = kSamePointTolerance * scale;
  // Bound: a pass either adds a vertex (at most max_vertices_ times) or makes
  // the nearest facet exact (once per facet, and facets are created only when
  // vertices are added), so the passes are finite; the guard below is a
  // generous cap that the argument says is never reached.
  const std::size_t pass_limit = (max_vertices_ + 1) * (facets_.size() + 1);
  for (std::size_t pass = 0; pass < pass_limit; ++pass) {
    const std::int32_t nearest = nearest_facet();
    if (nearest < 0) {
      result.status = QualityStatus::numerical_failure;
      return result;
    }
    Facet& nearest_facet_ref = facets_[static_cast<std::size_t>(nearest)];
    if (!nearest_facet_ref.exact) {
      // Trust only planes computed from the vertices; a pencil plane's
      // rounding must not decide the answer.
      if (!make_facet_geometry(nearest_facet_ref)) {
        result.status = QualityStatus::numerical_failure;
        return result;
      }
      continue;
    }
    const Point normal = nearest_facet_ref.normal;
    const double offset = nearest_facet_ref.offset;
    Point candidate;
    const double support_value = support(normal, candidate);
    bool converged = support_value - offset <= termination_tol;
    if (!converged) {
      // A support point that is already a vertex means the gap is rounding.
      for (std::size_t v = 0; v < vertex_count_ && !converged; ++v) {
        converged = (vertices_[v] - candidate).template lpNorm<Eigen::Infinity>() <= same_point_tol;
      }
    }
    if (converged) {
      result.epsilon = offset > 0.0 ? offset : 0.0;
      result.status = QualityStatus::ok;
      return result;
    }
    if (vertex_count_ == max_vertices_) {
      result.status = QualityStatus::capacity_exceeded;
      return result;
    }
    ++result.iterations;
    if (!add_vertex(candidate, nearest, visible_tol)) {
      result.status =
          out_of_facets_ ? QualityStatus::capacity_exceeded : QualityStatus::numerical_failure;
      return result;
    }
  }
  result.status = QualityStatus::capacity_exceeded;
  return result;
}

template <int D>
bool ExpandingPolytope<D>::complete_hull(std::span<const Point> points,
                                         double visible_tol) noexcept {
  // Beneath-beyond over the remaining points: P only grows, so a point found
  // inside once stays inside; one pass over the points suffices. The search
  // left pencil planes behind: make every live facet exact first.
  for (std::size_t i = 0; i < high_water_; ++i) {
    if (facets_[i].live && !facets_[i].exact && !make_facet_geometry(facets_[i])) {
      return false;
    }
  }
  use_pencil_ = false;
  struct RestorePencil {
    bool& flag;
    ~RestorePencil() { flag = true; }
  } restore{use_pencil_};
  for (const Point& point : points) {
    std::int32_t beyond = -1;
    for (std::size_t i = 0; i < high_water_ && beyond < 0; ++i) {
      const Facet& facet = facets_[i];
      if (facet.live && facet.normal.dot(point) - facet.offset > visible_tol) {
        beyond = static_cast<std::int32_t>(i);
      }
    }
    if (beyond < 0) {
      continue;
    }
    if (vertex_count_ == max_vertices_ || !add_vertex(point, beyond, visible_tol)) {
      return false;
    }
  }
  return true;
}

template <int D>
double ExpandingPolytope<D>::hull_volume() noexcept {
  // Sum of the cones from the interior point over the facets.
  double volume = 0.0;
  for (std::size_t i = 0; i < high_water_; ++i) {
    Facet& facet = facets_[i];
    if (facet.live && !facet.exact && !make_facet_geometry(facet)) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (facet.live) {
      volume += (facet.offset - facet.normal.dot(interior_)) * facet.area / D;
    }
  }
  return volume;
}

namespace {

template <int D>
bool all_finite(std::span<const Eigen::Matrix<double, D, 1>> points) noexcept {
  for (const auto& point : points) {
    if (!point.allFinite()) {
      return false;
    }
  }
  return true;
}

template <int D>
struct UnionSupport {
  std::span<const Eigen::Matrix<double, D, 1>> points;
  double operator()(const Eigen::Matrix<double, D, 1>& direction,
                    Eigen::Matrix<double, D, 1>& out) const noexcept {
    double best = -std::numeric_limits<double>::infinity();
    std::size_t best_index = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double value = points[i].dot(direction);
      if (value > best) {
        best = value;
        best_index = i;
      }
    }
    out = points[best_index];
    return best;
  }
};

// Support of the sum over contacts of conv({0} U contact wrenches).
template <int D>
struct MinkowskiSupport {
  std::span<const Eigen::Matrix<double, D, 1>> points;
  std::span<const std::size_t> counts;
  double operator()(const Eigen::Matrix<double, D, 1>& direction,
                    Eigen::Matrix<double, D, 1>& out) const noexcept {
    out.setZero();
    double total = 0.0;
    std::size_t begin = 0;
    for (const std::size_t count : counts) {
      double best = 0.0;
      std::size_t best_index = points.size();
      for (std::size_t i = begin; i < begin + count; ++i) {
        const double value = points[i].dot(direction);
        if (value > best) {
          best = value;
          best_index = i;
        }
      }
      if (best_index < points.size()) {
        out += points[best_index];
        total += best;
      }
      begin += count;
    }
    return total;
  }
};

}  // namespace

template <int D>
QualityResult ExpandingPolytope<D>::epsilon(std::span<const Point> points) noexcept {
  reset();
  QualityResult result;
  if (!all_finite<D>(points)) {
    result.status = QualityStatus::invalid_input;
    return result;
  }
  if (points.size() > max_vertices_) {
    result.status = QualityStatus::capacity_exceeded;
    return result;
  }
  if (points.size() < static_cast<std::size_t>(D + 1)) {
    result.status = QualityStatus::not_full_dimensional;
    return result;
  }
  double scale = 0.0;
  for (const Point& point : points) {
    scale = std::max(scale, point.norm());
  }
  UnionSupport<D> support{points};
  return search(support, scale);
}

template <int D>
QualityResult ExpandingPolytope<D>::epsilon_and_volume(std::span<const Point> points) noexcept {
  QualityResult result = epsilon(points);
  if (result.status != QualityStatus::ok) {
    result.volume = 0.0;
    return result;
  }
  double scale = 0.0;
  for (const Point& point : points) {
    scale = std::max(scale, point.norm());
  }
  if (!complete_hull(points, kVisibleTolerance * scale)) {
    result.status =
        out_of_facets_ ? QualityStatus::capacity_exceeded : QualityStatus::numerical_failure;
    result.epsilon = 0.0;
    result.volume = 0.0;
    return result;
  }
  result.volume = hull_volume();
  if (std::isnan(result.volume)) {
    result.status = QualityStatus::numerical_failure;
    result.epsilon = 0.0;
    result.volume = 0.0;
  }
  return result;
}

template <int D>
QualityResult ExpandingPolytope<D>::epsilon_minkowski(
    std::span<const Point> points, std::span<const std::size_t> wrench_counts) noexcept {
  reset();
  QualityResult result;
  std::size_t total = 0;
  for (const std::size_t count : wrench_counts) {
    total += count;
  }
  if (total != points.size() || !all_finite<D>(points)) {
    result.status = QualityStatus::invalid_input;
    return result;
  }
  double scale = 0.0;
  std::size_t begin = 0;
  for (const std::size_t count : wrench_counts) {
    double largest = 0.0;
    for (std::size_t i = begin; i < begin + count; ++i) {
      largest = std::max(largest, points[i].norm());
    }
    scale += largest;
    begin += count;
  }
  MinkowskiSupport<D> support{points, wrench_counts};
  return search(support, scale);
}

template class ExpandingPolytope<3>;
template class ExpandingPolytope<6>;

}  // namespace planner::quality
