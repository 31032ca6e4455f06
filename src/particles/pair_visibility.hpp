#pragma once
/// \file
/// \brief (internal) Visibility across polygon walls: the pairs of a neighbour list whose
/// straight segment crosses land are dropped (docs/particles.md, "Visibility").
#include <vector>

#include "seiche/particles/neighbour_search.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche::walls {

class PolygonIndex;

/// Where a ghost was made: for the image of a ring (wall >= 0), that wall, the edges that hold
/// the wall point p (-1 unused) and p; wall = -1 for every other ghost.
struct GhostWallPoint {
  int wall = -1;
  int edges[2] = {-1, -1};
  double point[2] = {0, 0};
};

/// A wall whose edges hide pairs, with its index among the closest-point walls.
struct HidingWall {
  int wall;
  const PolygonIndex* edges;
};

/// Drops from `list` (rows of the real particles of `store`, j real or ghost) the pairs that
/// the visibility rule hides: a real pair (i, j) whose segment x_i x_j meets an edge of a hiding
/// wall; a ghost pair (i, g), g the image of a ring made at wall point p, when g lies in the
/// water or the segment x_i p meets an edge other than those holding p; a pair with any other
/// ghost g whose segment x_i x_g meets an edge. Rows keep their order. `radius`: every
/// particle's support radius.
void drop_hidden_pairs(const std::vector<HidingWall>& walls, const std::vector<GhostWallPoint>& ghosts,
                       const ParticleStore& store, const double* radius, NeighbourList& list,
                       int threads);

}  // namespace seiche::walls
