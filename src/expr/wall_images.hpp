#pragma once
/// \file
/// \brief The wall-image terms of a pair term (docs/expressions.md, "Wall images"): what the
/// neighbour j is as a ghost. The semantic check resolves their names here; the lowering reads
/// them from the Role::WallImage fields that the ghost code fills (GhostBoundary::ImageFields).
#include <string>
#include <vector>

#include "ast.hpp"

namespace seiche::expr {

struct WallImageName {
  const char* name;
  Resolution resolution;
  ValueType type;
  unsigned dependence;
};

/// The term named `name` (image_j, image_offset_j, own_image_ij), or nullptr.
const WallImageName* find_wall_image_name(const std::string& name);
/// Their names, for "did you mean".
std::vector<std::string> wall_image_names();

}  // namespace seiche::expr
