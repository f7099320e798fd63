// The fast exact Ferrari-Canny epsilon: an expanding-polytope search that
// grows, inside the GWS, a polytope whose vertices are wrench points, refining
// only the facet nearest the origin, until that facet's plane supports the
// whole point set. Fixed memory sized at construction; no allocation per call.
//
// Why exact: let P be the current polytope (vertices from the set W, origin
// inside) and f its facet nearest the origin, with unit normal u and offset
// d. P is inside conv(W), so eps(W) >= d. The support value h(u) = max w.u
// bounds eps(W) <= h(u). The search stops when h(u) - d <= tol (tol = 1e-12 x
// the largest wrench norm), so the answer is within tol of the true epsilon.
// If the nearest facet has d <= 0 when it stops, the plane separates the
// origin from W: not strictly inside, epsilon 0.
//
// Why it ends: every non-final iteration adds a support point lying strictly
// beyond a facet of P, hence not yet a vertex, so at most N - D - 1 points are
// added (N wrench points). The Minkowski (L-infinity) variant is bounded by
// the vertex capacity given at construction and reports capacity_exceeded past
// it. All inner loops run over fixed-size pools (facets, horizon, stack).
//
// Why hand-written (STYLE: prefer a library): Qhull builds the whole hull and
// allocates per call; no maintained library offers the origin-nearest facet
// search on fixed memory.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/quality/quality_result.hpp"

namespace planner::quality {

// Largest facet count of a simplicial (D-1)-sphere with n vertices (upper
// bound theorem, Stanley 1975); sizes the facet pool.
std::size_t max_facets_of_polytope(std::size_t vertex_count, int dimension) noexcept;

template <int D>
class ExpandingPolytope {
  static_assert(D >= 2 && D <= 6, "facet keys pack D-2 vertex ids into 64 bits");

 public:
  using Point = Eigen::Matrix<double, D, 1>;

  // max_points: the largest wrench set passed to epsilon()/epsilon_and_volume();
  // also the vertex capacity of the Minkowski search. max_facets: 0 sizes the
  // facet pool by the upper bound theorem for max_points vertices, which no
  // hull can exceed (for 6-D that is n(n-4)(n-5)/6 facets, ~250 bytes each);
  // a smaller budget makes a call that needs more report capacity_exceeded.
  // Allocates everything; nothing after.
  explicit ExpandingPolytope(std::size_t max_points, std::size_t max_facets = 0);

  std::size_t max_points() const noexcept { return max_vertices_; }
  std::size_t facet_capacity() const noexcept { return facets_.size(); }
  // Largest facet-pool use since construction, to size max_facets.
  std::size_t peak_facets() const noexcept { return peak_facets_; }

  // Epsilon of the L1 GWS conv(points). volume is NaN (not computed).
  // \note real-time safe: no allocation, no exceptions, bounded loops.
  QualityResult epsilon(std::span<const Point> points) noexcept;

  // Epsilon and the volume of conv(points): continues the same polytope to
  // the whole hull (beneath-beyond), so it costs more than epsilon().
  // \note real-time safe.
  QualityResult epsilon_and_volume(std::span<const Point> points) noexcept;

  // Epsilon of the L-infinity GWS: the Minkowski sum over contacts of
  // conv({0} U contact wrenches). points holds the contacts' wrenches one
  // contact after another, wrench_counts how many each has. The sum is never
  // enumerated: its support function is the sum of per-contact supports.
  // Polytope vertices are limited to max_points(); volume is NaN.
  // \note real-time safe.
  QualityResult epsilon_minkowski(std::span<const Point> points,
                                  std::span<const std::size_t> wrench_counts) noexcept;

 private:
  struct Facet {
    Point normal;         // outward unit normal
    double offset = 0.0;  // normal . x on the facet plane (distance of the origin)
    double area = 0.0;    // (D-1)-volume of the facet simplex
    std::array<std::uint16_t, D> vertex{};    // ids into vertices_
    std::array<std::int32_t, D> neighbour{};  // facet opposite vertex[j]
    std::uint64_t vertex_mask = 0;            // bit per vertex id, with mask_keys_ only
    std::uint32_t visit_epoch = 0;
    double distance = 0.0;  // of the point being added, set when classified
    bool visible = false;
    bool live = false;
    bool exact = false;  // plane and area from the vertices, not from the pencil
  };
  struct HorizonRidge {
    std::array<std::uint16_t, D> vertex{};  // the new facet's vertices (apex at apex_slot)
    int apex_slot = 0;
    std::uint64_t vertex_mask = 0;  // the ridge's D-1 vertices (mask_keys_)
    std::int32_t outside_facet = -1;
    int outside_slot = 0;
    Point visible_normal;  // plane of the visible facet this ridge bounded
    double visible_offset = 0.0;
    double visible_distance = 0.0;
  };
  struct LinkEntry {
    std::uint64_t key = 0;
    std::int32_t facet = -1;
    int slot = 0;
  };
  struct LinkSlot {
    LinkEntry entry;
    std::uint32_t epoch = 0;  // the cell is empty unless this is the current epoch_
    bool paired = false;
  };
  // Bit of a vertex id in a ridge or facet mask; 0 unless mask_keys_, so
  // the masks stay defined (unused) for larger vertex sets.
  std::uint64_t vertex_bit(std::uint16_t vertex) const noexcept {
    return mask_keys_ ? std::uint64_t{1} << vertex : 0;
  }

  template <class Support>
  QualityResult search(Support& support, double scale) noexcept;
  template <class Support>
  bool build_simplex(Support& support, double scale) noexcept;
  bool add_vertex(const Point& point, std::int32_t first_visible, double visible_tol) noexcept;
  bool make_facet_geometry(Facet& facet) noexcept;
  void set_plane(Facet& facet, const Point& normal, double offset) noexcept;
  bool pencil_geometry(Facet& facet, const HorizonRidge& ridge) noexcept;
  std::int32_t allocate_facet() noexcept;
  std::int32_t nearest_facet() const noexcept;
  bool complete_hull(std::span<const Point> points, double visible_tol) noexcept;
  double hull_volume() noexcept;
  void reset() noexcept;

  std::size_t max_vertices_;
  // Ridge keys as vertex-id bit masks (ids fit in 64 bits), else sorted ids
  // packed 16 bits each.
  bool mask_keys_;
  std::vector<Point> vertices_;
  std::vector<std::int32_t> vertex_source_;  // input index of each vertex, -1 if a sum
  std::vector<std::uint8_t> point_used_;     // per input point: already a vertex
  std::size_t vertex_count_ = 0;
  std::vector<Facet> facets_;
  // Offset of each live facet, +infinity for a free one: the nearest-facet
  // scan, run once per pass, reads this contiguous array instead of the pool.
  std::vector<double> live_offset_;
  std::vector<std::int32_t> free_facets_;
  std::size_t free_count_ = 0;
  std::size_t high_water_ = 0;
  std::size_t peak_facets_ = 0;
  bool out_of_facets_ = false;
  // Pencil planes in the epsilon search; exact planes while completing the
  // hull for the volume, where every visibility decision shapes the result.
  bool use_pencil_ = true;
  std::vector<std::int32_t> stack_;
  std::vector<std::int32_t> visible_list_;
  std::vector<HorizonRidge> horizon_;
  std::vector<LinkEntry> links_;
  static constexpr std::size_t kLinkTableSize = 4096;  // power of two
  std::vector<LinkSlot> link_table_;
  std::uint32_t epoch_ = 0;
  Point interior_ = Point::Zero();
};

extern template class ExpandingPolytope<3>;
extern template class ExpandingPolytope<6>;

}  // namespace planner::quality
