// <polygon> with its <hole>s (islands): the rings, then the checks of a valid polygon with holes.
#include <string>
#include <vector>

#include "model_builder.hpp"
#include "seiche/core/polygon_rings.hpp"

namespace seiche::case_reader {
namespace {

/// The vertices of `element` (a <polygon> or a <hole>), at least 3 and enclosing an area.
std::optional<polygon_rings::Ring> read_ring(const Element* element, CaseContext& context) {
  const auto vertices = context.points(element, "vertices");
  if (!vertices) return std::nullopt;
  const std::string name = "<" + std::string(element->Name()) + ">";
  if (vertices->size() < 3) {
    context.error_at_attribute(element, "vertices",
                               name + " needs at least 3 vertices, it has " +
                                   std::to_string(vertices->size()));
    return std::nullopt;
  }
  polygon_rings::Ring ring;
  for (const Vector3& vertex : *vertices) ring.push_back({vertex[0], vertex[1]});
  if (polygon_rings::twice_signed_area(ring) == 0) {
    context.error_at_attribute(element, "vertices", name + " encloses no area");
    return std::nullopt;
  }
  return ring;
}

}  // namespace

bool read_polygon(const Element* element, CaseContext& context, Shape& shape) {
  shape.kind = Shape::Kind::Polygon;
  if (context.dimension != 2) {
    context.error(element, "<polygon> needs a 2D case (this one is " + std::to_string(context.dimension) + "D)");
    return false;
  }
  const auto outer = read_ring(element, context);
  std::vector<const Element*> hole_elements = children(element, "hole");
  std::vector<polygon_rings::Ring> holes;
  bool complete = outer.has_value();
  for (const Element* hole : hole_elements) {
    const auto ring = read_ring(hole, context);
    complete = complete && ring.has_value();
    if (ring) holes.push_back(*ring);
  }
  if (!complete) return false;
  const auto problems = polygon_rings::polygon_problems(*outer, holes);
  for (const polygon_rings::RingProblem& problem : problems)
    context.error_at_attribute(problem.ring < 0 ? element : hole_elements[problem.ring], "vertices",
                               problem.message);
  if (!problems.empty()) return false;
  shape.vertices = *outer;
  shape.holes = holes;
  return true;
}

}  // namespace seiche::case_reader
