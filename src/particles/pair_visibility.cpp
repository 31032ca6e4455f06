/// \file
/// \brief Visibility across polygon walls (pair_visibility.hpp).
///
/// Which real pairs can cross land. A pair of the list is closer than its radius R <= Rmax, the
/// largest radius of all particles. If the segment x_i x_j meets an edge at a point q, then
/// |x_i - q| + |q - x_j| = |x_i - x_j| < R, so the smaller of the two terms is below R/2: one end
/// of the pair lies within R/2 <= Rmax/2 of an edge. So only pairs with an end flagged "within
/// Rmax/2 of an edge" are tested (the flag is computed a little wider, by a relative 1e-9, so
/// rounding cannot leave one out); every other real pair is kept without a test. Ghost pairs are
/// all tested (there are few: ghosts exist only within Rmax of a wall). A ring image is tested by
/// the segment to its source, which may be longer than Rmax (up to Rmax plus twice the source's
/// distance to the wall), so that test never takes the shortcut.
#include "pair_visibility.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "polygon_index.hpp"

namespace seiche::walls {
namespace {

bool segment_hidden(const std::vector<HidingWall>& walls, const double* from, const double* to) {
  for (const HidingWall& wall : walls)
    if (wall.edges->segment_meets(from, to)) return true;
  return false;
}

/// Real particles within `reach` of an edge of a hiding wall.
std::vector<char> near_walls(const std::vector<HidingWall>& walls, const double* const* x,
                             std::size_t real, double reach, int threads) {
  std::vector<char> near(real, 0);
  const auto count = static_cast<std::ptrdiff_t>(real);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const double point[2] = {x[0][k], x[1][k]};
    for (const HidingWall& wall : walls)
      if (wall.edges->any_within(-1, point, reach)) near[k] = 1;
  }
  return near;
}

/// Moves the rows, each cut to its first kept[i] entries, together (in order).
void compact_rows(NeighbourList& list, const std::vector<std::uint32_t>& kept) {
  const std::size_t real = list.particle_count();
  std::uint64_t write = 0;
  for (std::size_t i = 0; i < real; ++i) {
    const std::uint64_t begin = list.offsets[i];
    if (write != begin)
      std::memmove(list.neighbours.data() + write, list.neighbours.data() + begin,
                   kept[i] * sizeof(std::uint32_t));
    list.offsets[i] = write;
    write += kept[i];
  }
  list.offsets[real] = write;
  list.neighbours.resize(write);
}

}  // namespace

void drop_hidden_pairs(const std::vector<HidingWall>& walls, const std::vector<GhostOrigin>& ghosts,
                       const ParticleStore& store, const double* radius, NeighbourList& list,
                       int threads) {
  const std::size_t real = store.real_count();
  if (walls.empty() || list.particle_count() != real) return;
  const double* x[2] = {store.component(store.position(), 0), store.component(store.position(), 1)};
  double largest = 0.0;
  for (std::size_t k = 0; k < store.size(); ++k) largest = std::max(largest, radius[k]);
  const std::vector<char> near = near_walls(walls, x, real, 0.5 * largest * (1.0 + 1e-9), threads);

  // A ring's image that lies in the water (it went through land thinner than twice its
  // distance) stands for no land: no pair sees it.
  std::vector<char> image_in_water(ghosts.size(), 0);
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    if (ghosts[g].wall < 0) continue;
    const double at[2] = {x[0][real + g], x[1][real + g]};
    for (const HidingWall& wall : walls) image_in_water[g] = image_in_water[g] || wall.edges->in_water(at);
  }

  std::vector<std::uint32_t> kept(real, 0);
  bool dropped = false;
  const auto rows = static_cast<std::ptrdiff_t>(real);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) reduction(|| : dropped)
  for (std::ptrdiff_t i = 0; i < rows; ++i) {
    const double from[2] = {x[0][i], x[1][i]};
    std::uint32_t* row = list.neighbours.data() + list.offsets[i];
    const std::size_t length = list.offsets[i + 1] - list.offsets[i];
    std::uint32_t count = 0;
    const bool near_i = near[i] != 0;
    for (std::size_t k = 0; k < length; ++k) {
      const std::uint32_t j = row[k];
      bool hidden = false;
      if (j < real) {
        if (j != static_cast<std::uint32_t>(i) && (near_i || near[j])) {
          const double to[2] = {x[0][j], x[1][j]};
          hidden = segment_hidden(walls, from, to);
        }
      } else {
        const GhostOrigin& made = ghosts[j - real];
        if (made.wall >= 0) {
          const double source[2] = {x[0][made.source], x[1][made.source]};
          hidden = image_in_water[j - real] ||
                   (made.source != static_cast<std::uint32_t>(i) && segment_hidden(walls, from, source));
        } else {
          const double to[2] = {x[0][j], x[1][j]};
          hidden = segment_hidden(walls, from, to);
        }
      }
      row[count] = j;
      count += hidden ? 0 : 1;
    }
    kept[i] = count;
    dropped = dropped || count != length;
  }
  if (dropped) compact_rows(list, kept);
}

}  // namespace seiche::walls
