#pragma once
/// \file
/// \brief The boundaries of the ghost tests: a box, ellipse or polygon wall, a periodic or mirror
/// axis.
#include <array>
#include <vector>

#include "seiche/core/model.hpp"

namespace seiche {

/// A wall following a shape of `kind` (its geometry left to the caller).
inline Boundary wall_of(Shape::Kind kind) {
  Boundary wall;
  wall.kind = Boundary::Kind::Wall;
  wall.shape.kind = kind;
  return wall;
}

inline Boundary box_wall(std::array<double, 3> lower, std::array<double, 3> upper) {
  Boundary wall = wall_of(Shape::Kind::Box);
  wall.shape.lower = lower;
  wall.shape.upper = upper;
  return wall;
}

inline Boundary ellipse_wall(double cx, double cy, double a, double b) {
  Boundary wall = wall_of(Shape::Kind::Ellipse);
  wall.shape.centre = {cx, cy, 0};
  wall.shape.semi_axes = {a, b, 0};
  return wall;
}

/// A polygon wall: the outer ring and its holes (islands).
inline Boundary polygon_wall(const std::vector<std::array<double, 2>>& outer,
                             const std::vector<std::vector<std::array<double, 2>>>& holes = {}) {
  Boundary wall = wall_of(Shape::Kind::Polygon);
  wall.shape.vertices = outer;
  wall.shape.holes = holes;
  return wall;
}

inline Boundary axis_boundary(Boundary::Kind kind, int axis) {
  Boundary boundary;
  boundary.kind = kind;
  boundary.axis = axis;
  return boundary;
}

}  // namespace seiche
