#pragma once
/// \file
/// \brief (internal) The functions of each wall shape's file, for the registry's lines.
#include <string>

#include "seiche/core/model.hpp"
#include "wall_shape.hpp"

namespace seiche::walls {

std::string box_wall_problem(const Shape& shape, int dimension);
void add_box_wall(const Shape& shape, int dimension, WallParts& parts);

std::string ellipse_wall_problem(const Shape& shape, int dimension);
void add_ellipse_wall(const Shape& shape, int dimension, WallParts& parts);

std::string polygon_wall_problem(const Shape& shape, int dimension);
void add_polygon_wall(const Shape& shape, int dimension, WallParts& parts);

}  // namespace seiche::walls
