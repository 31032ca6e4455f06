// <polygon> with its <hole>s (islands): the rings, then the checks of a valid polygon with holes.
#include <string>
#include <vector>

#include "gis_inputs.hpp"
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

/// Refuses what only a file polygon takes (layer, feature, ...) and a polygon without vertices.
bool check_in_case_polygon(const Element* element, CaseContext& context) {
  for (const char* attribute : {"layer", "feature", "field", "value", "crs"})
    if (context.present(element, attribute)) {
      context.error_at_attribute(element, attribute,
                                 std::string("attribute '") + attribute + "' of <polygon> chooses "
                                 "what to read from a file: it needs file=\"...\"");
      return false;
    }
  if (!context.present(element, "vertices")) {
    context.error(element, "<polygon> needs its vertices: vertices=\"x,y; x,y; x,y\" or "
                           "file=\"shore.geojson\" (a vector file)");
    return false;
  }
  return true;
}

/// A polygon read from a vector file (read_gis_files.cpp), checked like one written in the case.
bool read_file_polygon(const Element* element, CaseContext& context, const Model& model,
                       Shape& shape) {
  if (!children(element, "hole").empty()) {
    context.error(children(element, "hole").front(),
                  "a <polygon> read from a file takes its islands from the file's interior rings, "
                  "not from <hole> elements");
    return false;
  }
  if (!read_polygon_file(element, context, model, shape)) return false;
  const auto problems = polygon_rings::polygon_problems(shape.vertices, shape.holes);
  for (const polygon_rings::RingProblem& problem : problems)
    context.error_at_attribute(element, "file",
                               (problem.ring < 0 ? std::string("the shoreline: ")
                                                 : "island " + std::to_string(problem.ring) + ": ") +
                                   problem.message);
  return problems.empty();
}

}  // namespace

bool read_polygon(const Element* element, CaseContext& context, const Model& model, Shape& shape) {
  shape.kind = Shape::Kind::Polygon;
  if (context.dimension != 2) {
    context.error(element, "<polygon> needs a 2D case (this one is " + std::to_string(context.dimension) + "D)");
    return false;
  }
  if (context.present(element, "file")) return read_file_polygon(element, context, model, shape);
  if (!check_in_case_polygon(element, context)) return false;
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
