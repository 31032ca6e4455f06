// CellGrid's counting sort must equal an independent stable sort by cell (std::stable_sort of
// the indices by the cell each point is in), on points in cell order, in random order, clustered
// into few cells, and with points outside the box or NaN (clamped into the boundary cells), in
// 1D, 2D and 3D; cell_start must delimit each cell's points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "seiche/particles/cell_grid.hpp"

namespace seiche {
namespace {

enum class Order { Sorted, Random, Clustered };

void check_sort(int dimension, Order order, std::size_t count, std::size_t begin) {
  std::mt19937 random(static_cast<unsigned>(count + 13 * dimension + 101 * int(order)));
  std::uniform_real_distribution<double> unit(-0.1, 1.1);  // a little outside [0, 1]
  std::vector<double> axis[3];
  for (int a = 0; a < 3; ++a) axis[a].resize(begin + count);
  for (std::size_t k = 0; k < begin + count; ++k)
    for (int a = 0; a < dimension; ++a)
      axis[a][k] = order == Order::Clustered ? 0.5 + 0.01 * unit(random) : unit(random);
  if (count > 10) axis[0][begin + 3] = std::numeric_limits<double>::quiet_NaN();
  const double* coordinates[3] = {axis[0].data(), axis[1].data(), axis[2].data()};
  const double lower[3] = {0, 0, 0}, upper[3] = {1, 1, 1};
  CellGrid grid;
  grid.layout(dimension, lower, upper, 0.07, 1u << 20);
  if (order == Order::Sorted) {
    // Put the points in cell order first (the steady state of a run).
    std::vector<std::size_t> by_cell(begin + count);
    std::iota(by_cell.begin(), by_cell.end(), 0);
    const auto cell_of = [&](std::size_t k) {
      int c[3] = {0, 0, 0};
      for (int a = 0; a < dimension; ++a) c[a] = grid.coordinate(a, axis[a][k]);
      return grid.cell_index(c);
    };
    std::stable_sort(by_cell.begin(), by_cell.end(),
                     [&](std::size_t p, std::size_t q) { return cell_of(p) < cell_of(q); });
    std::vector<double> moved[3];
    for (int a = 0; a < 3; ++a)
      for (std::size_t k : by_cell) moved[a].push_back(axis[a][k]);
    for (int a = 0; a < 3; ++a) axis[a] = moved[a];
  }
  grid.sort(coordinates, begin, begin + count);

  std::vector<std::size_t> cell(count);
  for (std::size_t k = 0; k < count; ++k) {
    int c[3] = {0, 0, 0};
    for (int a = 0; a < dimension; ++a) c[a] = grid.coordinate(a, axis[a][begin + k]);
    cell[k] = grid.cell_index(c);
    ASSERT_EQ(grid.cells()[k], cell[k]);
  }
  std::vector<std::uint32_t> expected(count);
  std::iota(expected.begin(), expected.end(), static_cast<std::uint32_t>(begin));
  std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t p, std::uint32_t q) {
    return cell[p - begin] < cell[q - begin];
  });
  ASSERT_EQ(grid.sorted(), expected);
  for (std::size_t c = 0; c < grid.cell_count(); ++c)
    for (std::uint32_t k = grid.cell_start(c); k < grid.cell_start(c + 1); ++k)
      ASSERT_EQ(cell[grid.sorted()[k] - begin], c);
  ASSERT_EQ(grid.cell_start(grid.cell_count()), count);
}

TEST(CellGridSort, EqualsStableSortByCellForSortedRandomAndClusteredPoints) {
  for (int dimension = 1; dimension <= 3; ++dimension)
    for (Order order : {Order::Sorted, Order::Random, Order::Clustered})
      for (std::size_t count : {0u, 1u, 7u, 64u, 1000u, 20000u})
        check_sort(dimension, order, count, count % 2 ? 5 : 0);
}

}  // namespace
}  // namespace seiche
