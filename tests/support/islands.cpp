// The islands of a lake's wet mask and their stream-function values (stream_function.hpp).
#include <algorithm>
#include <limits>

#include "support/stream_function.hpp"

namespace seiche::test_support {
namespace {

constexpr int kOuter = -1;  // label of the land that reaches the grid's edge
constexpr int kWater = -2;

/// Labels every cell: kWater, kOuter, or the index of its island in `islands`.
std::vector<int> label_land(const GridVectorField& transport, std::vector<Island>& islands) {
  const RegularGrid& grid = transport.grid;
  std::vector<int> label(grid.size(), kWater);
  std::vector<std::uint8_t> seen(grid.size(), 0);
  std::vector<std::size_t> stack, region;
  for (std::size_t seed = 0; seed < grid.size(); ++seed) {
    if (transport.wet[seed] || seen[seed]) continue;
    bool reaches_edge = false;
    region.clear();
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      region.push_back(c);
      const int i = static_cast<int>(c % static_cast<std::size_t>(grid.nx));
      const int j = static_cast<int>(c / static_cast<std::size_t>(grid.nx));
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) {
            reaches_edge = true;
            continue;
          }
          const std::size_t n = grid.index(ni, nj);
          if (transport.wet[n] || seen[n]) continue;
          seen[n] = 1;
          stack.push_back(n);
        }
    }
    const int id = reaches_edge ? kOuter : static_cast<int>(islands.size());
    for (std::size_t c : region) label[c] = id;
    if (reaches_edge) continue;
    Island island;
    island.cells = region;
    std::sort(island.cells.begin(), island.cells.end());
    for (std::size_t c : region) {
      island.x += grid.centre_x(static_cast<int>(c % static_cast<std::size_t>(grid.nx)));
      island.y += grid.centre_y(static_cast<int>(c / static_cast<std::size_t>(grid.nx)));
    }
    island.x /= static_cast<double>(region.size());
    island.y /= static_cast<double>(region.size());
    islands.push_back(std::move(island));
  }
  return label;
}

}  // namespace

std::vector<Island> find_islands(const GridVectorField& transport) {
  const RegularGrid& grid = transport.grid;
  std::vector<Island> islands;
  const std::vector<int> label = label_land(transport, islands);
  struct Direction {
    int di, dj;
  };
  constexpr Direction kDirections[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (std::size_t k = 0; k < islands.size(); ++k) {
    const int id = static_cast<int>(k);
    double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
    int cuts = 0;
    for (const Direction& d : kDirections) {
      // One cut per row (east, west) or column (north, south): from the island's last cell in
      // that line along d, over wet cells, to the first cell that is not wet.
      const int lines = d.di != 0 ? grid.ny : grid.nx;
      const int length = d.di != 0 ? grid.nx : grid.ny;
      for (int line = 0; line < lines; ++line) {
        int last = -1;  // position along the line of the island's last cell in direction d
        for (int s = 0; s < length; ++s) {
          const int along = (d.di + d.dj) > 0 ? s : length - 1 - s;
          const int i = d.di != 0 ? along : line, j = d.di != 0 ? line : along;
          if (label[grid.index(i, j)] == id) last = along;
        }
        if (last < 0) continue;
        double integral = 0.0;  // sum of (-q_y, q_x) . d over the cut's cells
        int along = last + (d.di + d.dj);
        int end_label = kOuter;  // off the grid: the outer shore
        for (; along >= 0 && along < length; along += d.di + d.dj) {
          const int i = d.di != 0 ? along : line, j = d.di != 0 ? line : along;
          const std::size_t c = grid.index(i, j);
          if (!transport.wet[c]) {
            end_label = label[c];
            break;
          }
          integral += -transport.y[c] * d.di + transport.x[c] * d.dj;
        }
        if (end_label != kOuter) continue;
        // psi(shore) - psi(island) = dx * integral, psi(shore) = 0.
        const double value = -grid.spacing * integral;
        sum += value;
        low = std::min(low, value);
        high = std::max(high, value);
        ++cuts;
      }
    }
    islands[k].cuts = cuts;
    islands[k].psi = cuts > 0 ? sum / cuts : 0.0;
    islands[k].spread = cuts > 0 ? high - low : 0.0;
  }
  return islands;
}

}  // namespace seiche::test_support
