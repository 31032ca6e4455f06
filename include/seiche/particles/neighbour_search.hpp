#pragma once
/// \file
/// \brief Cell-linked neighbour search, in the spirit of CompactNSearch: a handful of verbs.
///
///   NeighbourSearch search(dimension);
///   search.set_domain(lower, upper);     // once: the box the particles live in
///   search.sort(store, radius_field);    // counting sort by cell + physical reorder (every k
///   steps) ghosts.rebuild(store, radius_field); // (boundary module) mirror / periodic images
///   search.build(store, radius_field);   // neighbour lists of the real particles
///   const NeighbourList& list = search.list();
///
/// The list of particle i holds every particle j (real or ghost, i itself included) with
/// |x_i - x_j| < max(R_i, R_j) (less the pairs a PairFilter drops: set_pair_filter), so any pair radius an expression uses (R_i, R_j, their mean or
/// max) finds all its neighbours. The test is exactly `dx*dx + dy*dy + dz*dz < Rmax*Rmax` on the
/// doubles of the store, with dx = x_i - x_j and Rmax = max(R_i, R_j) (see `within_support`).
/// Cells are max_k R_k wide (ghosts included). The list is CSR (compressed rows): neighbours of i
/// are neighbours[offsets[i] .. offsets[i+1]), in increasing j, which makes every pair sum's
/// order, and so its rounding, independent of the thread count.
///
/// The search itself is open on every axis: periodic and mirror axes are served by ghost images
/// (GhostBoundary), so a pair's x_i - x_j is always the plain difference of stored positions.
///
/// Skin (Verlet list). Instead of building the list from scratch whenever positions or radii
/// change, a caller may build *candidate* lists once with a margin, the skin s:
///
///   const double skin = search.skin_width(store, radius_field);      // fraction * max R
///   ghosts.rebuild(store, radius_field, 0.0, skin);                 // candidate images too
///   search.build_candidates(store, radius_field, ghosts.candidate_points(), skin);
///   ... positions and radii change ...
///   if (!(ghosts.follow(store, radius_field) &&
///         search.refine(store, radius_field, ghosts.candidate_points())))
///     /* rebuild as above */;
///
/// Candidate j of i: |x_i - x_j| < max(R_i, R_j) + s at the build. `refine` derives the exact
/// list by testing every candidate with `within_support` on the current positions and radii:
/// the rows are exactly those `build` gives for the same store (same j, same order), so every
/// pair sum rounds the same way with or without the skin. The candidates stay valid while no
/// pair left out can have come within reach (see `refine` for the exact criterion).
#include <cstdint>
#include <vector>

#include "seiche/particles/cell_grid.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche {

/// Points that candidate lists see as neighbours j besides the store's real particles: the
/// candidate images of GhostBoundary (boundary.hpp). Image c sits at coordinates[a][c], copies
/// real particle source[c] (so its radius is the source's), and is store particle
/// real_count() + slot[c] when it is a ghost at present, or not in the store (slot[c] = -1).
struct ImagePoints {
  std::size_t count = 0;
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  const std::uint32_t* source = nullptr;
  const std::int32_t* slot = nullptr;
};

struct NeighbourList {
  std::vector<std::uint64_t> offsets;     ///< real_count + 1 entries
  std::vector<std::uint32_t> neighbours;  ///< j indices into the store (real or ghost)
  std::size_t pair_count() const { return neighbours.size(); }
  std::size_t particle_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

/// Drops pairs from a finished list: GhostBoundary's visibility across polygon walls
/// (boundary.hpp). `radius` holds every particle's support radius (real and ghost).
class PairFilter {
 public:
  virtual ~PairFilter() = default;
  virtual void filter(const ParticleStore& store, const double* radius, NeighbourList& list,
                      int threads) const = 0;
};

/// The pair rule of the list, written once: squared distance below the larger radius squared.
inline bool within_support(double squared_distance, double radius_i, double radius_j) {
  const double radius = radius_i > radius_j ? radius_i : radius_j;
  return squared_distance < radius * radius;
}

class NeighbourSearch {
 public:
  explicit NeighbourSearch(int dimension);

  /// The box the particles live in. The grid covers it widened by the largest radius (where the
  /// ghosts live) and clipped to the particles' bounding box; a particle outside still finds all
  /// its neighbours. `periodic_axes` is accepted for compatibility and not used: periodic
  /// neighbours come from GhostBoundary's periodic copies.
  void set_domain(const double* lower, const double* upper, const bool* periodic_axes = nullptr);

  /// A filter applied to every list that build(), build_candidates() and refine() derive (not
  /// to the candidate lists), or nullptr (the default: none). Not owned.
  void set_pair_filter(const PairFilter* filter) { pair_filter_ = filter; }

  /// Threads for build() and sort(); 0 (the default) uses OpenMP's current default.
  void set_threads(int threads) { threads_ = threads; }

  /// Sorts the real particles of every set by cell (counting sort) and reorders all fields of the
  /// store accordingly; ids move with their particles. Drops ghosts (the boundary rebuilds them).
  /// A uniform radius may be given instead of a field (radius_field = -1, uniform_radius > 0).
  void sort(ParticleStore& store, FieldId radius_field, double uniform_radius = 0.0);

  /// Builds the neighbour lists of the real particles from the current positions and radii of
  /// all particles (real and ghost). A uniform radius may be given instead of a field
  /// (radius_field = -1, uniform_radius > 0).
  void build(const ParticleStore& store, FieldId radius_field, double uniform_radius = 0.0);

  /// The skin as a fraction of the largest radius (default `default_skin_fraction`); must be
  /// >= 0. With 0 `refine` always fails (every change rebuilds).
  void set_skin_fraction(double fraction) { skin_fraction_ = fraction; }
  double skin_fraction() const { return skin_fraction_; }
  static constexpr double default_skin_fraction = 0.2;
  /// skin_fraction() times the largest radius of the real particles: the skin to pass to
  /// GhostBoundary::rebuild and build_candidates.
  double skin_width(const ParticleStore& store, FieldId radius_field,
                    double uniform_radius = 0.0) const;

  /// Builds candidate lists over the real particles of `store` and `images`: the row of real i
  /// holds every j (real: j < real_count(); image c: j = real_count() + c) with
  /// |x_i - x_j| < max(R_i, R_j) + skin, in increasing j. Remembers the positions and radii it
  /// was built from, then derives list() as `refine` does (the images' slots must be current).
  void build_candidates(const ParticleStore& store, FieldId radius_field,
                        const ImagePoints& images, double skin, double uniform_radius = 0.0);
  /// Derives list() from the candidates for the store's current positions and radii (ghosts
  /// included, which `images` must describe: GhostBoundary::follow done) when the candidates
  /// are still valid, i.e. the store has as many real particles and `images` as many points as
  /// at the build, and
  ///   max_i |dx_i| + max_j |dx_j| + max(0, max_i dR_i) <= skin - guard,
  /// dx the displacement since the build (i over the real particles, j over reals and images),
  /// dR the radius growth, guard = 1e-9 (max R + skin) a margin far above rounding. Then a pair
  /// left out (|d| >= max(R_i, R_j) + skin at the build) is still at least max(R_i, R_j) apart
  /// now (triangle inequality), so the list equals build()'s. Returns false otherwise (list()
  /// unchanged; the caller rebuilds), also when a position or radius is not finite.
  bool refine(const ParticleStore& store, FieldId radius_field, const ImagePoints& images,
              double uniform_radius = 0.0);
  /// True after build_candidates (until the next build(), sort() or forget_candidates()).
  bool has_candidates() const { return has_candidates_; }
  void forget_candidates() { has_candidates_ = false; }
  /// The candidate lists of the last build_candidates (j numbered as described there).
  const NeighbourList& candidates() const { return candidates_; }

  const NeighbourList& list() const { return list_; }
  /// The grid of the last build (for diagnostics and benchmarks).
  const CellGrid& grid() const { return grid_; }

 private:
  /// Lays grid_ over the first `count` points with cells `cell_width` wide.
  void layout_grid(const double* const* coordinates, std::size_t count, double cell_width);
  /// The rows of the first `real` points over all `total` points: every j with
  /// |x_i - x_j| < max(R_i, R_j) + skin, in increasing j (skin 0: the pair rule exactly).
  void build_rows(const double* const* coordinates, const double* radius, std::size_t total,
                  std::size_t real, double skin, NeighbourList& rows);
  /// list_ from candidates_ for the current store (no validity check).
  void filter_candidates(const ParticleStore& store, const double* radius,
                         const ImagePoints& images);

  int dimension_;
  int threads_ = 0;
  const PairFilter* pair_filter_ = nullptr;
  bool has_domain_ = false;
  double lower_[3] = {0, 0, 0}, upper_[3] = {0, 0, 0};
  NeighbourList list_;
  CellGrid grid_;
  // Positions and radii gathered in cell order, so the candidate loop reads contiguous memory.
  std::vector<double> sorted_coordinates_[3];
  std::vector<double> sorted_radii_;
  std::vector<double> uniform_radii_;
  std::vector<std::vector<std::uint32_t>> thread_rows_;  ///< per-thread neighbour buffers
  // The skin: candidate lists and what they were built from (reals, then images).
  double skin_fraction_ = default_skin_fraction;
  bool has_candidates_ = false;
  NeighbourList candidates_;
  double skin_ = 0.0, built_largest_radius_ = 0.0;
  std::size_t built_real_ = 0, built_images_ = 0;
  std::vector<double> built_coordinates_[3];
  std::vector<double> built_radii_;
};

}  // namespace seiche
