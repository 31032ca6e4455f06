#pragma once
/// \file
/// \brief (internal) Visibility across polygon walls: the pairs of a neighbour list whose
/// straight segment crosses land are dropped (docs/particles.md, "Visibility").
#include <cstdint>
#include <vector>

#include "seiche/particles/neighbour_search.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche::walls {

class PolygonIndex;

/// What made a ghost: for the image of a ring (wall >= 0), that wall and the real particle it
/// mirrors; wall = -1 for every other ghost.
struct GhostOrigin {
  int wall = -1;
  std::uint32_t source = 0;
};

/// A wall whose edges hide pairs.
struct HidingWall {
  const PolygonIndex* edges;
};

/// Drops from `list` (rows of the real particles of `store`, j real or ghost) the pairs that
/// the visibility rule hides: a real pair (i, j) whose segment x_i x_j meets an edge of a hiding
/// wall; a ghost pair (i, g), g the image of a ring of real particle s, when g lies in the water
/// or the segment x_i x_s meets an edge (i sees s's image only where it sees s; s = i is always
/// seen); a pair with any other ghost g whose segment x_i x_g meets an edge. Rows keep their order. `radius`: every
/// particle's support radius.
void drop_hidden_pairs(const std::vector<HidingWall>& walls, const std::vector<GhostOrigin>& ghosts,
                       const ParticleStore& store, const double* radius, NeighbourList& list,
                       int threads);

}  // namespace seiche::walls
