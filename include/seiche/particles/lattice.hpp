#pragma once
/// \file
/// \brief Lattice fill: the initial particle positions of a ParticleSet inside its Shape.
///
/// Lattice points are cell-centred on the shape's bounding box: along an axis with lower bound
/// `lower` and spacing dx, x_k = lower + (k + 1/2) dx, so a box [0, L] with dx = L/N holds exactly
/// N points per axis. A point belongs to the set when it lies inside the shape, taking each
/// lattice row's extent inside the shape as a half-open interval [x_begin, x_end).
/// - square: every axis spaced dx (1D, 2D, 3D);
/// - hexagonal (2D only): rows dx sqrt(3)/2 apart, points dx apart along a row, even rows
///   shifted by +dx/4 and odd rows by -dx/4 from the square positions (x = lower + (k + 3/4) dx,
///   then (k + 1/4) dx), so each point has six neighbours at distance dx and a box holds the
///   same number of points in every row;
/// - Box, Ellipse (ellipsoid in 3D, interval in 1D), Polygon (2D, even-odd rule over the outer
///   ring and its holes: inside the outer ring, outside every hole) are filled exactly; a Region shape yields the candidate points of the domain box (its test is a compiled
///   expression run later by the simulation code, see expr::compile_model).
/// A polygon set's clearance (ParticleSet::clearance) leaves out the points nearer than it to an
/// edge of the outer ring or of a hole: a point a small fraction of dx from a wall has its own
/// mirror image almost on top of it, and at a corner of the shore the kernel-sum calibration of
/// the lake model cannot give it a positive area.
/// Jitter (ParticleSet::jitter, a fraction of dx, below 1/2) then moves every coordinate by a
/// uniform random amount in [-jitter dx, +jitter dx], reproducibly from ParticleSet::jitter_seed
/// (a 64-bit Mersenne twister with its own double conversion: the same points on every platform).
#include <array>
#include <cstddef>
#include <vector>

#include "seiche/core/model.hpp"

namespace seiche {

using LatticePoint = std::array<double, 3>;  ///< unused components are 0

/// \brief The positions of `set`'s particles, in lattice order (x fastest, then y, then z).
std::vector<LatticePoint> lattice_positions(const ParticleSet& set, int dimension,
                                            const std::array<double, 3>& domain_lower,
                                            const std::array<double, 3>& domain_upper);
/// \brief The same for set `set_index` of `model`.
std::vector<LatticePoint> lattice_positions(const Model& model, std::size_t set_index);

/// \brief How many points lattice_positions returns, without allocating them (row by row, so it
/// is fast even for huge counts; when the rows alone exceed 1e7 the count is the shape's measure
/// over the lattice cell measure, which is what a memory check needs). Saturates at SIZE_MAX.
std::size_t lattice_point_count(const ParticleSet& set, int dimension,
                                const std::array<double, 3>& domain_lower,
                                const std::array<double, 3>& domain_upper);

/// \brief The length / area / volume of one lattice cell: dx^d (square), dx^2 sqrt(3)/2
/// (hexagonal). Multiplying it by a depth gives a water-column volume.
double lattice_cell_measure(const ParticleSet& set, int dimension);

/// \brief The axis-aligned bounding box of a Box, Ellipse or Polygon shape (a polygon's outer
/// ring); false, and zeros, for a Region, which covers the domain.
bool shape_bounding_box(const Shape& shape, int dimension, std::array<double, 3>& lower,
                        std::array<double, 3>& upper);

}  // namespace seiche
