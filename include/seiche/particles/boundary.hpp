#pragma once
/// \file
/// \brief Ghost particles: the mirror images that stand in for what lies beyond a solid wall, or
/// the translated copies across a periodic axis. A ghost copies every scalar field of its source
/// particle, reflects every vector field v -> L v and maps every tensor field T -> L T L^T, L the
/// image's linear map (a mirror image is mirror-symmetric in every field, which gives free slip
/// for velocity and carries the source's free surface, docs/numerics.md trap 3; L T L^T is the
/// gradient of the mirrored vector field, when T is the gradient of a vector field). Periodic
/// ghosts copy vectors and tensors unchanged (L = I).
///
///   check_boundaries(model.boundaries, dimension, sink);   // at case validation
///   GhostBoundary ghosts(model.boundaries, dimension, lower, upper);
///   ghosts.rebuild(store, radius_field);       // after positions change: which images, where
///   ghosts.refresh(store, fields_to_refresh);  // after fields change: copy values into ghosts
///   ghosts.confine(store, velocity_field);     // push particles that crossed a wall back inside
///
/// Which images. Let Rmax be the largest support radius of the real particles. The images are
/// made in this order, each step also acting on the images of the earlier steps:
///  1. each periodic axis a (period P = upper_a - lower_a): a point within Rmax of the lower face
///     gets a copy at x + P e_a, one within Rmax of the upper face a copy at x - P e_a;
///  2. each axis-aligned mirror plane (the faces of a Box wall, the two domain faces of a Mirror
///     axis), axis by axis: a point on the inner side within Rmax of the plane x_a = c gets the
///     image with x_a -> 2c - x_a (so near a box corner the double image appears too);
///  3. each closest-point wall (2D: an ellipse; a polygon, each of its rings: the outer ring,
///     then the holes in order): a real particle in the water within Rmax of a ring gets the
///     mirror image x' = 2p - x through p, the ring's closest point to x, with the linear map
///     L = I - 2 n n^T, n = (x - p)/|x - p| (the ring's unit normal at p where x is on it). So a
///     particle may get one image per ring within reach (docs/particles.md, "Polygon walls").
/// Rmax, not the particle's own radius, decides: a neighbour with a larger radius may reach the
/// image, and the neighbour list must hold every pair within max(R_i, R_j) (neighbour_search.hpp).
///
/// Candidates (the neighbour skin, neighbour_search.hpp). `rebuild` with a margin m > 0 also
/// keeps the *candidate* images: those the rules make with Rmax + m in place of Rmax (a superset
/// of the ghosts, each image made by the same steps in the same order). `follow` then brings the
/// ghosts up to date after positions or radii changed, without a new search: it moves every
/// candidate to the current image of its source and makes the ghosts exactly the images a fresh
/// `rebuild` (margin 0) would make now, in its order, with every field filled; so the store is
/// bitwise the same either way. It fails when a fresh rebuild would make an image that is not a
/// candidate (a point came within Rmax of a face since the build), and the caller rebuilds.
#include <cstdint>
#include <memory>
#include <vector>

#include "seiche/core/diagnostics.hpp"
#include "seiche/core/model.hpp"
#include "seiche/particles/neighbour_search.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche {
namespace walls {
class ClosestPointWall;
}

/// Reports, at each boundary's position, what GhostBoundary cannot do: a wall shape outside the
/// wall registry (wall_shapes.hpp) or one its entry refuses (an ellipse outside 2D, an invalid
/// polygon, ...), an axis outside the dimension, a periodic axis of zero length. The case reader
/// calls it at validation.
void check_boundaries(const std::vector<Boundary>& boundaries, int dimension,
                      const double* domain_lower, const double* domain_upper, DiagnosticSink& sink);

/// Visibility (docs/particles.md): with a polygon wall, GhostBoundary is also the PairFilter that
/// drops the pairs whose segment crosses land; pass pair_filter() to NeighbourSearch.
class GhostBoundary : public PairFilter {
 public:
  /// Boundaries that check_boundaries rejects are ignored.
  GhostBoundary(const std::vector<Boundary>& boundaries, int dimension, const double* domain_lower,
                const double* domain_upper);

  bool empty() const { return planes_.empty() && walls_.empty() && periodic_axes_.empty(); }

  /// This, when a wall hides pairs (a polygon), for NeighbourSearch::set_pair_filter; else nullptr
  /// (boxes, ellipses, mirror and periodic axes hide nothing).
  const PairFilter* pair_filter() const { return hiding_.empty() ? nullptr : this; }
  /// Drops the pairs the visibility rule hides (docs/particles.md, "Visibility"); needs the
  /// ghosts of the list's store to be this object's current ghosts.
  void filter(const ParticleStore& store, const double* radius, NeighbourList& list,
              int threads) const override;

  /// Makes the images (see the file comment), sizes the store's ghost range, and fills every
  /// field of every ghost (positions, copied scalars, mapped vectors); a ghost's id is its
  /// source's. A uniform radius may be given instead of a field (radius_field = -1).
  /// With `margin` > 0 also keeps the candidate images of Rmax + margin (file comment).
  void rebuild(ParticleStore& store, FieldId radius_field, double uniform_radius = 0.0,
               double margin = 0.0);
  /// What follow() fills in the ghosts: every field, or only the positions and the radius field
  /// (what the neighbour search reads), the other fields then left to the caller's refresh()
  /// (the executor refreshes what each pair stage reads at j, just before it runs).
  enum class Fill { EveryField, PositionAndRadius };
  /// Moves the candidates to the current images of their sources and makes the ghosts what
  /// rebuild(store, radius_field, uniform_radius) would make now (file comment), with the fields
  /// `fill` names. Returns false, the ghosts then unspecified, when one of those images is not a
  /// candidate or the number of real particles changed since the rebuild.
  bool follow(ParticleStore& store, FieldId radius_field, double uniform_radius = 0.0,
              Fill fill = Fill::EveryField);
  /// The candidates as points for NeighbourSearch::build_candidates / refine: current
  /// positions, sources, and each one's ghost index (or -1). Valid until the next rebuild or
  /// follow.
  ImagePoints candidate_points() const;
  std::size_t candidate_count() const { return candidates_.size(); }
  /// Copies the current values of `fields` from sources into ghosts (vectors and tensors mapped;
  /// the position field, if listed, is recomputed from the source's position).
  void refresh(ParticleStore& store, const std::vector<FieldId>& fields) const;
  /// Reflects particles that left a wall's interior back inside it (and their normal velocity,
  /// if `velocity_field` >= 0); wraps positions across periodic axes. Returns how many moved;
  /// `reflected`, when given, receives how many of them a wall pushed back (wraps not counted).
  std::size_t confine(ParticleStore& store, FieldId velocity_field,
                      std::size_t* reflected = nullptr) const;
  /// Signed distance of a point to the walls (negative inside the basin; -inf with no wall):
  /// the largest signed distance over the walls and mirror planes.
  double wall_distance(const double* point) const;

  std::size_t ghost_count() const { return images_.size(); }
  /// The real particle ghost k copies (ghost k is store index real_count() + k).
  std::uint32_t source(std::size_t ghost) const { return images_[ghost].source; }

  /// Store fields that describe each ghost's image rather than copy its source (-1: not kept),
  /// read by the pair terms image_j, image_offset_j and own_image_ij (docs/expressions.md):
  ///  - `reflected` (scalar): 1 for a ghost made by at least one wall or mirror reflection, 0 for
  ///    a pure periodic copy;
  ///  - `offset` (vector): for a reflected ghost x_ghost - (x_source + T), T the periodic
  ///    translations of its chain (which come before any reflection), computed as exactly
  ///    x_ghost - x_source when T = 0; 0 for a pure periodic copy;
  ///  - `source_id` (scalar): the source's id for a reflected ghost, 0 for a pure periodic copy.
  /// Real particles keep 0 in them (the store's zero fill: nothing else writes these fields).
  /// `refresh`, `rebuild` and `follow` compute them for the ghosts instead of copying.
  struct ImageFields {
    FieldId reflected = -1;
    FieldId offset = -1;
    FieldId source_id = -1;
  };
  void set_image_fields(const ImageFields& fields) { image_fields_ = fields; }

 private:
  /// position = linear * x_source + offset; vectors map by `linear` alone. `reflected`: a wall
  /// or mirror reflection is part of the map; `shift`: the periodic translation T applied before
  /// the first reflection (the image rules make every periodic copy before any reflection).
  /// `wall` >= 0: the image of a ring of closest-point wall `wall`.
  struct Image {
    std::uint32_t source;
    double linear[3][3];
    double offset[3];
    bool reflected = false;
    double shift[3] = {0, 0, 0};
    int wall = -1;
  };
  /// The plane x_axis = position; `inward` is +1 when the interior is x_axis > position.
  struct Plane {
    int axis;
    double position;
    double inward;
  };
  /// Ring `ring` of closest-point wall `wall`: one image operation.
  struct Ring {
    int wall;
    int ring;
  };
  /// A candidate image: made from point `parent` (a real particle if < real_count(), else
  /// candidate parent - real_count()) by `operation` (periodic axis k: 2k up, 2k + 1 down; then
  /// the planes, then the rings, numbered on).
  struct Candidate {
    Image image;
    std::uint32_t parent;
    int operation;
  };
  void add_wall(const Boundary& boundary);
  /// The image x -> linear (from(x)) + offset.
  static Image compose(const Image& from, const double linear[3][3], const double offset[3]);
  /// One pass of the image rules over the real particles and the candidates, in the rules'
  /// order. `create`: makes the candidates (reach largest_radius + margin). Always: marks as
  /// ghosts those a rebuild with margin 0 would make (reach largest_radius), and (not creating)
  /// re-derives the ring images. Returns false when such a ghost is not a candidate
  /// (ghost_walk.cpp).
  bool walk(const ParticleStore& store, double largest_radius, double margin, bool create);
  /// The state and steps of one walk (ghost_walk.cpp).
  class Walk;
  /// Ghosts from the marked candidates: images_, the store's ghost range, ids, the fields
  /// `fill` names (of radius field `radius_field`); and the candidates' current positions.
  void place_ghosts(ParticleStore& store, Fill fill, FieldId radius_field);
  /// The image after a reflection of `before` (its map `image` already composed): marks it
  /// reflected and keeps the periodic translation of the unreflected chain.
  static Image reflected_image(Image image, const Image& before);
  bool is_image_field(FieldId field) const;
  /// Writes one of image_fields_ for every ghost (image_fields.cpp).
  void refresh_image_field(ParticleStore& store, FieldId field) const;
  /// refresh() of one tensor field: T -> L T L^T.
  void refresh_tensor(ParticleStore& store, FieldId field) const;

  int dimension_;
  double lower_[3] = {0, 0, 0}, upper_[3] = {0, 0, 0};
  std::vector<int> periodic_axes_;
  std::vector<Plane> planes_;  ///< in axis order
  std::vector<std::shared_ptr<walls::ClosestPointWall>> walls_;  ///< ellipses, polygons
  std::vector<Ring> rings_;    ///< every ring of walls_, in wall order
  std::vector<int> hiding_;    ///< the walls_ whose edges hide pairs
  std::vector<Image> images_;  ///< the ghosts: ghost k is store index real_count() + k
  std::vector<Candidate> candidates_;
  std::vector<char> is_ghost_;                ///< per candidate
  /// Scratch of the walk along a ring (ghost_walk.cpp), kept so that a step allocates nothing:
  /// per real particle, whether it is near the ring, whether it is not surely beyond the largest
  /// radius, and its closest point there (5 doubles).
  std::vector<char> walk_near_;
  std::vector<char> walk_within_radius_;
  std::vector<double> walk_closest_;
  std::vector<std::int32_t> slots_;           ///< per candidate: ghost index or -1
  std::vector<std::uint32_t> candidate_sources_;
  std::vector<double> candidate_coordinates_[3];
  std::size_t built_real_ = 0;
  ImageFields image_fields_;
};

}  // namespace seiche
