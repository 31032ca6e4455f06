/// \file
/// \brief The box wall: its faces are axis-aligned mirror planes (boundary.hpp, rule 2), in 1D,
/// 2D and 3D.
#include "wall_registry_entries.hpp"

namespace seiche::walls {

std::string box_wall_problem(const Shape& shape, int dimension) {
  for (int a = 0; a < dimension; ++a)
    if (!(shape.upper[a] > shape.lower[a])) return "a box wall needs lower < upper on every axis";
  return {};
}

void add_box_wall(const Shape& shape, int dimension, WallParts& parts) {
  for (int a = 0; a < dimension; ++a) {
    parts.planes.push_back({a, shape.lower[a], +1.0});
    parts.planes.push_back({a, shape.upper[a], -1.0});
  }
}

}  // namespace seiche::walls
