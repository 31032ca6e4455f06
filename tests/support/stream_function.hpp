#pragma once
/// \brief The stream function of a depth-integrated 2D flow q = b v and the gyres it shows.
///
/// Sign convention: q_x = d(psi)/dy, q_y = -d(psi)/dx, so psi > 0 inside a counter-clockwise gyre
/// (positive vorticity) and psi < 0 inside a clockwise one; psi = 0 on the outer shore of a closed
/// basin. Then grad(psi) = (-q_y, q_x) and laplace(psi) = -(d q_y/dx - d q_x/dy) = -curl(q).
///
/// Islands: on an island's shore psi is a constant, the net transport between the outer shore and
/// the island: psi(island) - psi(shore) = integral of grad(psi) . dl = integral of
/// (q_x dy - q_y dx) along any path from the shore to the island (Batchelor 1967, sec. 2.2; for a
/// steady, divergence-free transport every path gives the same value). `find_islands` takes it
/// along straight cuts of wet cells, one in every row and every column that crosses the island,
/// from the island's last cell to the outer shore, and averages them.
///
/// Pipeline: particles -> regular grid by Shepard interpolation with the Wendland C2 weight
/// (`interpolate_to_grid`), or a grid solver's own cell-centred field; then `stream_function`
/// solves the finite-volume Poisson problem whose fluxes are the face averages of (-q_y, q_x), i.e.
/// the least-squares fit of grad(psi) to the rotated transport, with psi = 0 on the outer shore (the
/// faces between wet cells and the land that reaches the grid's edge, and the grid's edge itself)
/// and psi = the island's value on each island's faces; `find_gyres` counts the sign-definite
/// regions where |psi| exceeds a fraction of its maximum.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace seiche::test_support {

/// \brief A regular grid of square cells; cell (i, j) has centre
/// (origin_x + (i + 1/2) spacing, origin_y + (j + 1/2) spacing), stored at index i + nx j.
struct RegularGrid {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double spacing = 1.0;
  int nx = 0;
  int ny = 0;

  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * static_cast<std::size_t>(j);
  }
  double centre_x(int i) const { return origin_x + (i + 0.5) * spacing; }
  double centre_y(int j) const { return origin_y + (j + 0.5) * spacing; }
};

/// \brief A vector field on the cells of a grid with a wet mask (dry cells hold zeros).
struct GridVectorField {
  RegularGrid grid;
  std::vector<std::uint8_t> wet;
  std::vector<double> x;
  std::vector<double> y;
};

/// \brief An island: a connected region of dry cells (8-neighbour: two dry cells that share a
/// corner leave no face for water between them) that does not reach the grid's edge.
struct Island {
  std::vector<std::size_t> cells;
  double x = 0.0, y = 0.0;  ///< centroid of its cells
  double psi = 0.0;    ///< psi on its shore: the mean net transport over the cuts, m^3/s
  double spread = 0.0; ///< largest minus smallest cut (0 for a steady, divergence-free transport)
  int cuts = 0;        ///< the straight cuts that reach the outer shore
};

/// \brief A scalar field on the cells of a grid with a wet mask (and, for psi, the islands).
struct GridScalarField {
  RegularGrid grid;
  std::vector<std::uint8_t> wet;
  std::vector<double> values;
  std::vector<Island> islands;
};

/// \brief The islands of the wet mask of `transport`, each with its psi: along every row and
/// every column that crosses the island, the cut of wet cells from the island's last cell
/// outwards (east, west, north and south) that ends on the outer land or the grid's edge gives
/// psi(island) = -dx sum over its cells of (-q_y, q_x) . d, d the cut's direction; a cut that
/// ends on another island is not used. An island with no such cut keeps psi = 0.
std::vector<Island> find_islands(const GridVectorField& transport);

/// \brief Shepard interpolation of particle vectors onto the grid's cell centres:
/// q(c) = sum_j W(|c - r_j|, R) q_j / sum_j W(|c - r_j|, R), W the Wendland C2 shape
/// (1 - q/2)^4 (2 q + 1) with q = 2 r / R (Wendland 1995). A cell is wet when `inside` says so
/// (when given) and some particle lies within `support_radius`.
GridVectorField interpolate_to_grid(std::span<const double> x, std::span<const double> y,
                                    std::span<const double> value_x,
                                    std::span<const double> value_y, const RegularGrid& grid,
                                    double support_radius,
                                    const std::function<bool(double, double)>& inside = {});

/// \brief psi of the transport field (see the file comment); solved by conjugate gradients to a
/// relative residual of 1e-12, with the islands of `find_islands` as the boundary values on
/// their shores. Dry cells get psi = 0; the islands are returned with the field.
GridScalarField stream_function(const GridVectorField& transport);

/// \brief One gyre: a connected (4-neighbour) region of wet cells where sign * psi exceeds the
/// threshold, and its extremum.
struct Gyre {
  int sign = 0;           ///< +1 counter-clockwise (psi > 0), -1 clockwise
  double extremum = 0.0;  ///< psi at its extremal cell
  double x = 0.0;         ///< centre of that cell
  double y = 0.0;
  std::size_t cells = 0;  ///< size of the region
};

/// \brief The gyres of psi: regions where |psi| > significance * max |psi| (ordered by |extremum|,
/// largest first). Empty when psi vanishes.
std::vector<Gyre> find_gyres(const GridScalarField& psi, double significance = 0.2);

/// \brief The gyres of psi by topographic prominence, which does not depend on how high the
/// saddle between two gyres happens to lie: for each sign, the wet cells are flooded from the
/// largest sign * psi down to 0 (4-neighbour union-find); where two flooded regions meet, the
/// one with the lower peak ends there, its prominence its peak less that level; a region that
/// reaches psi = 0 without meeting a higher one has its peak as prominence. A gyre is a peak
/// whose prominence is at least `fraction` of max |psi|. Gyre::cells is its region's size when
/// it ended. Ordered by |extremum|, largest first.
std::vector<Gyre> find_prominent_gyres(const GridScalarField& psi, double fraction = 0.2);

}  // namespace seiche::test_support
