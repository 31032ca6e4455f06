#pragma once
/// \file
/// \brief The boundaries of the ghost tests: a box or ellipse wall, a periodic or mirror axis.
#include <array>

#include "seiche/core/model.hpp"

namespace seiche {

inline Boundary box_wall(std::array<double, 3> lower, std::array<double, 3> upper) {
  Boundary wall;
  wall.kind = Boundary::Kind::Wall;
  wall.shape.kind = Shape::Kind::Box;
  wall.shape.lower = lower;
  wall.shape.upper = upper;
  return wall;
}

inline Boundary ellipse_wall(double cx, double cy, double a, double b) {
  Boundary wall;
  wall.kind = Boundary::Kind::Wall;
  wall.shape.kind = Shape::Kind::Ellipse;
  wall.shape.centre = {cx, cy, 0};
  wall.shape.semi_axes = {a, b, 0};
  return wall;
}

inline Boundary axis_boundary(Boundary::Kind kind, int axis) {
  Boundary boundary;
  boundary.kind = kind;
  boundary.axis = axis;
  return boundary;
}

}  // namespace seiche
