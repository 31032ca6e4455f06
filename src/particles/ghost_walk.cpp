/// \file
/// \brief One pass of the image rules (boundary.hpp): the periodic copies, then the mirror
/// planes, then the rings of the closest-point walls, over the real particles and the candidate
/// images made so far. Creating, it makes the candidates; following, it re-marks the ghosts
/// among the listed candidates and moves the ring images with their sources.
#include <algorithm>

#include "image_map.hpp"
#include "seiche/particles/boundary.hpp"
#include "wall_shape.hpp"

namespace seiche {
namespace {
/// Real particles from which a ring's closest points are found with every thread (the flagship's
/// 4408 particles: its refinements and builds are 3-8 % faster on two threads than on one).
constexpr std::ptrdiff_t kParallelWalk = 2048;
}  // namespace

/// The state of one walk: the points it acts on and the cursor over the candidates. The points
/// are the real particles (p < real, identity map) and the candidates made so far
/// (p >= real: candidates_[p - real]); a point makes ghosts only if it is real or a ghost.
class GhostBoundary::Walk {
 public:
  Walk(GhostBoundary& boundary, const ParticleStore& store, double largest_radius, double margin,
       bool create)
      : boundary_(boundary),
        real_(store.real_count()),
        largest_radius_(largest_radius),
        reach_(largest_radius + margin),
        create_(create) {
    if (create) {
      boundary_.candidates_.clear();
      boundary_.is_ghost_.clear();
    }
    for (int a = 0; a < boundary_.dimension_; ++a) x_[a] = store.component(store.position(), a);
  }

  /// Periodic axis `axis`, operations `operation` (copy up) and `operation` + 1 (copy down).
  bool periodic_axis(int axis, int operation) {
    const double lower = boundary_.lower_[axis], upper = boundary_.upper_[axis];
    double offset_up[3] = {0, 0, 0}, offset_down[3] = {0, 0, 0};
    offset_up[axis] = upper - lower;
    offset_down[axis] = -(upper - lower);
    const std::size_t existing = real_ + cursor_;
    for (std::size_t p = 0; p < existing; ++p) {
      const double c = coordinate_of(p, axis);
      const bool maker = makes_ghosts(p);
      const double below = c - lower, above = upper - c;
      if (!decide(p, operation, maker && below < largest_radius_, below < reach_,
                  [&] { return compose(point_image(p), kIdentity, offset_up); }))
        return false;
      if (!decide(p, operation + 1, maker && above < largest_radius_, above < reach_,
                  [&] { return compose(point_image(p), kIdentity, offset_down); }))
        return false;
    }
    return true;
  }

  /// The mirror planes planes_[first, last) of one axis; plane k is operation `operation` + k.
  bool mirror_planes(std::size_t first, std::size_t last, int operation) {
    const int axis = boundary_.planes_[first].axis;
    const std::size_t existing = real_ + cursor_;
    for (std::size_t p = 0; p < existing; ++p) {
      const double c = coordinate_of(p, axis);
      const bool maker = makes_ghosts(p);
      for (std::size_t k = first; k < last; ++k) {
        const Plane& plane = boundary_.planes_[k];
        const double inside = (c - plane.position) * plane.inward;
        const bool ghost = maker && inside >= 0.0 && inside < largest_radius_;
        const bool candidate = inside >= 0.0 && inside < reach_;
        const auto reflection = [&] {
          double reflect[3][3];
          std::copy(&kIdentity[0][0], &kIdentity[0][0] + 9, &reflect[0][0]);
          reflect[axis][axis] = -1.0;
          double offset[3] = {0, 0, 0};
          offset[axis] = 2.0 * plane.position;
          const Image before = point_image(p);
          return reflected_image(compose(before, reflect, offset), before);
        };
        if (!decide(p, operation + static_cast<int>(k), ghost, candidate, reflection))
          return false;
      }
    }
    return true;
  }

  /// Ring r of a closest-point wall (operation `operation`), for the real particles.
  bool ring(std::size_t r, int operation) {
    const walls::ClosestPointWall& wall = *boundary_.walls_[boundary_.rings_[r].wall];
    const int ring = boundary_.rings_[r].ring;
    find_closest_points(wall, ring);
    for (std::size_t k = 0; k < real_; ++k) {
      const double point[2] = {x_[0][k], x_[1][k]};
      const bool is_listed = listed(k, operation);
      // Nothing to decide far from the ring (for a new candidate, or a ghost), unless a
      // candidate of this point must be moved.
      const bool near = boundary_.walk_near_[k] != 0;
      if (!near && !is_listed) continue;
      const walls::WallPoint closest = near ? closest_point(k) : wall.closest(ring, point, reach_);
      const bool on_inner_side = closest.signed_distance <= 0.0;
      const bool ghost = boundary_.walk_within_radius_[k] != 0 && on_inner_side &&
                         -closest.signed_distance < largest_radius_;
      const bool candidate = on_inner_side && -closest.signed_distance < reach_;
      const auto reflection = [&] { return ring_image(k, r, closest); };
      if (is_listed) boundary_.candidates_[cursor_].image = reflection();  // where the source is now
      if (!decide(k, operation, ghost, candidate, reflection)) return false;
    }
    return true;
  }

  /// The closest points of ring `ring` to the real particles not surely beyond it, into the
  /// boundary's scratch: independent read-only queries (a polygon's nearest edge is most of a
  /// walk's time), so they run in parallel; the decisions stay in particle order in ring().
  /// Also whether each is not surely beyond the largest radius (the ghost rule's first test):
  /// following, that is the test made here; creating, it is made for the near particles only,
  /// the only ones ring() decides for.
  void find_closest_points(const walls::ClosestPointWall& wall, int ring) {
    boundary_.walk_near_.assign(real_, 0);
    boundary_.walk_within_radius_.assign(real_, 0);
    boundary_.walk_closest_.resize(5 * real_);
    const double near_reach = create_ ? reach_ : largest_radius_;
    const auto count = static_cast<std::ptrdiff_t>(real_);
#pragma omp parallel for schedule(dynamic, 512) if (count >= kParallelWalk)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const double point[2] = {x_[0][k], x_[1][k]};
      if (wall.surely_beyond(ring, point, near_reach)) continue;
      const walls::WallPoint closest = wall.closest(ring, point, reach_);
      double* stored = &boundary_.walk_closest_[5 * static_cast<std::size_t>(k)];
      stored[0] = closest.point[0], stored[1] = closest.point[1];
      stored[2] = closest.normal[0], stored[3] = closest.normal[1];
      stored[4] = closest.signed_distance;
      boundary_.walk_near_[k] = 1;
      boundary_.walk_within_radius_[k] =
          create_ ? !wall.surely_beyond(ring, point, largest_radius_) : 1;
    }
  }

  walls::WallPoint closest_point(std::size_t k) const {
    const double* stored = &boundary_.walk_closest_[5 * k];
    return walls::WallPoint{{stored[0], stored[1]}, {stored[2], stored[3]}, stored[4]};
  }

  /// Every listed candidate was met (following), or trivially (creating).
  bool met_every_candidate() const { return cursor_ == boundary_.candidates_.size(); }

 private:
  Image point_image(std::size_t p) const {
    if (p >= real_) return boundary_.candidates_[p - real_].image;
    Image self{static_cast<std::uint32_t>(p), {}, {0, 0, 0}};
    std::copy(&kIdentity[0][0], &kIdentity[0][0] + 9, &self.linear[0][0]);
    return self;
  }

  double coordinate_of(std::size_t p, int axis) const {
    if (p < real_) return x_[axis][p];
    const Image& image = boundary_.candidates_[p - real_].image;
    double source[3] = {0, 0, 0};
    for (int a = 0; a < boundary_.dimension_; ++a) source[a] = x_[a][image.source];
    return mapped_coordinate(image.linear, image.offset, axis, source, boundary_.dimension_);
  }

  bool makes_ghosts(std::size_t p) const {
    return p < real_ || boundary_.is_ghost_[p - real_] != 0;
  }

  /// Following: whether the next candidate is point p's image by operation `op`.
  bool listed(std::size_t p, int op) const {
    const auto& candidates = boundary_.candidates_;
    return !create_ && cursor_ < candidates.size() && candidates[cursor_].parent == p &&
           candidates[cursor_].operation == op;
  }

  /// One decision of the rules for point p and `operation`: `ghost` with reach Rmax,
  /// `candidate` with reach Rmax + margin (creating only). Returns false when a ghost is due
  /// that is not a candidate. `make` gives the image (called when one is made).
  template <typename Make>
  bool decide(std::size_t p, int operation, bool ghost, bool candidate, const Make& make) {
    bool exists;
    if (create_) {
      exists = candidate;
      if (exists) {
        boundary_.candidates_.push_back({make(), static_cast<std::uint32_t>(p), operation});
        boundary_.is_ghost_.push_back(0);
      }
    } else {
      exists = listed(p, operation);
    }
    if (!exists) return !ghost;
    boundary_.is_ghost_[cursor_++] = ghost ? 1 : 0;
    return true;
  }

  /// The mirror of real particle k through the closest point p of ring r:
  /// x -> x - 2 ((x - p).n) n, i.e. linear = I - 2 n n^T, offset = 2 (p.n) n.
  Image ring_image(std::size_t k, std::size_t r, const walls::WallPoint& closest) const {
    const double* n = closest.normal;
    const double p_dot_n = closest.point[0] * n[0] + closest.point[1] * n[1];
    double reflect[3][3];
    std::copy(&kIdentity[0][0], &kIdentity[0][0] + 9, &reflect[0][0]);
    double offset[3] = {0, 0, 0};
    for (int row = 0; row < 2; ++row) {
      for (int c = 0; c < 2; ++c) reflect[row][c] -= 2.0 * n[row] * n[c];
      offset[row] = 2.0 * p_dot_n * n[row];
    }
    Image before{static_cast<std::uint32_t>(k), {}, {0, 0, 0}};
    std::copy(&kIdentity[0][0], &kIdentity[0][0] + 9, &before.linear[0][0]);
    Image image = reflected_image(compose(before, reflect, offset), before);
    image.wall = boundary_.rings_[r].wall;
    return image;
  }

  GhostBoundary& boundary_;
  const std::size_t real_;
  const double largest_radius_;
  const double reach_;
  const bool create_;
  const double* x_[3] = {nullptr, nullptr, nullptr};
  /// Candidates are visited in the order they were made; the next one.
  std::size_t cursor_ = 0;
};

bool GhostBoundary::walk(const ParticleStore& store, double largest_radius, double margin,
                         bool create) {
  Walk walk(*this, store, largest_radius, margin, create);
  int operation = 0;
  for (int axis : periodic_axes_) {
    if (!walk.periodic_axis(axis, operation)) return false;
    operation += 2;
  }
  for (std::size_t first = 0; first < planes_.size();) {
    std::size_t last = first;
    while (last < planes_.size() && planes_[last].axis == planes_[first].axis) ++last;
    if (!walk.mirror_planes(first, last, operation)) return false;
    first = last;
  }
  operation += static_cast<int>(planes_.size());
  for (std::size_t r = 0; r < rings_.size(); ++r, ++operation)
    if (!walk.ring(r, operation)) return false;
  return walk.met_every_candidate();
}

}  // namespace seiche
