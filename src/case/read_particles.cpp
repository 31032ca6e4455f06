// <particles> (lattice, shape, initial values) and <boundaries> (walls, periodic and mirror axes).
#include <cmath>
#include <map>

#include "model_builder.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/fetch.hpp"
#include "seiche/particles/lattice.hpp"

namespace seiche::case_reader {
namespace {

const char* const shape_names[] = {"box", "ellipse", "polygon", "region"};

std::string axis_name(int d) { return std::string(1, "xyz"[d]); }

const char* shape_element_name(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::Box: return "box";
    case Shape::Kind::Ellipse: return "ellipse";
    case Shape::Kind::Polygon: return "polygon";
    case Shape::Kind::Region: return "region";
  }
  return "shape";
}

}  // namespace

std::optional<Shape> read_shape(const Element* owner, CaseContext& context, const Model& model) {
  const Element* element = nullptr;
  for (const char* name : shape_names)
    if (!element) element = child(owner, name);
  if (element == nullptr) return std::nullopt;  // reported by the structure check
  Shape shape;
  shape.where = context.where(element);
  const std::string kind = element->Name();
  const int dimension = context.dimension;
  if (kind == "box") {
    shape.kind = Shape::Kind::Box;
    const auto lower = context.vector(element, "lower");
    const auto upper = context.vector(element, "upper");
    if (!lower || !upper) return std::nullopt;
    shape.lower = *lower;
    shape.upper = *upper;
    for (int d = 0; d < dimension; ++d) {
      if (!(shape.upper[d] > shape.lower[d])) {
        context.error(element, "<box> upper must exceed lower on every axis (axis " + axis_name(d) + ")");
        return std::nullopt;
      }
    }
  } else if (kind == "ellipse") {
    shape.kind = Shape::Kind::Ellipse;
    const auto centre = context.vector(element, "centre");
    const auto semi_axes = context.vector(element, "semi_axes");
    if (!centre || !semi_axes) return std::nullopt;
    shape.centre = *centre;
    shape.semi_axes = *semi_axes;
  } else if (kind == "polygon") {
    if (!read_polygon(element, context, model, shape)) return std::nullopt;
  } else {
    shape.kind = Shape::Kind::Region;
    shape.region = context.expression(element);
    shape.lower = model.domain_lower;
    shape.upper = model.domain_upper;
  }
  return shape;
}

void read_particle_sets(const Element* root, CaseContext& context, Model& model) {
  std::map<std::string, const Element*> first;
  for (const Element* element : children(root, "particles")) {
    ParticleSet set;
    set.name = context.word(element, "name");
    set.where = context.where(element);
    if (const auto [existing, inserted] = first.emplace(set.name, element); !inserted && !set.name.empty())
      context.error_at_attribute(element, "name",
                                 "duplicate particle set '" + set.name + "' (the first is on line " +
                                     std::to_string(context.where(existing->second).line) + ")");
    set.lattice = context.word(element, "lattice");
    if (set.lattice == "hexagonal" && context.dimension != 2)
      context.error_at_attribute(element, "lattice",
                                 "a hexagonal lattice needs a 2D case (this one is " +
                                     std::to_string(context.dimension) + "D); use 'square'");
    // A value in error stays 0 (spacing), which later checks read as "unknown, say no more".
    if (const auto spacing = context.number(element, "spacing")) set.spacing = *spacing;
    if (const auto jitter = context.number(element, "jitter")) set.jitter = *jitter;
    if (const auto clearance = context.number(element, "clearance")) set.clearance = *clearance;
    if (const auto seed = context.integer(element, "seed")) {
      if (*seed > 4294967295LL)
        context.error_at_attribute(element, "seed", "attribute 'seed' of <particles> must be below 2^32");
      else
        set.jitter_seed = static_cast<unsigned>(*seed);
    }
    const std::optional<Shape> shape = read_shape(element, context, model);
    if (shape && set.clearance > 0 && shape->kind != Shape::Kind::Polygon)
      context.error_at_attribute(element, "clearance",
                                 "attribute 'clearance' of <particles> applies to a <polygon> shape "
                                 "only (set '" + set.name + "' fills a <" +
                                     shape_element_name(shape->kind) + ">)");
    if (shape) {
      set.shape = *shape;
      Vector3 lower, upper;
      if (shape_bounding_box(set.shape, context.dimension, lower, upper)) {
        for (int d = 0; d < context.dimension; ++d) {
          const double slack = 1e-12 * (model.domain_upper[d] - model.domain_lower[d]);
          if (lower[d] < model.domain_lower[d] - slack || upper[d] > model.domain_upper[d] + slack) {
            const Element* shape_element = element->FirstChildElement();
            for (const char* name : shape_names)
              if (const Element* found = child(element, name)) shape_element = found;
            context.error(shape_element, "the shape of particle set '" + set.name +
                                             "' reaches outside the <domain> along " + axis_name(d) +
                                             " (every particle must start inside the domain)");
            break;
          }
        }
      }
    }
    for (const Element* initial : children(element, "initial")) {
      Equation equation;
      equation.field = context.word(initial, "field");
      equation.expression = context.expression(initial);
      equation.where = context.where(initial);
      if (!equation.field.empty() &&
          !check_field_name(equation.field, initial, "field", false, context, model))
        continue;
      set.initial_values.push_back(std::move(equation));
    }
    model.particle_sets.push_back(std::move(set));
  }
}

void read_boundaries(const Element* root, CaseContext& context, Model& model) {
  const Element* block = child(root, "boundaries");
  if (block == nullptr) return;
  std::map<int, const Element*> axis_owner;
  for (const Element* element = block->FirstChildElement(); element; element = element->NextSiblingElement()) {
    const std::string kind = element->Name();
    Boundary boundary;
    boundary.where = context.where(element);
    if (kind == "wall") {
      boundary.kind = Boundary::Kind::Wall;
      const std::optional<Shape> shape = read_shape(element, context, model);
      if (!shape) continue;
      boundary.shape = *shape;
    } else if (kind == "periodic" || kind == "mirror") {
      boundary.kind = kind == "periodic" ? Boundary::Kind::Periodic : Boundary::Kind::Mirror;
      const std::string axis = context.word(element, "axis");
      boundary.axis = axis_index(axis);
      if (boundary.axis < 0) continue;  // reported by the structure check
      if (boundary.axis >= context.dimension) {
        context.error_at_attribute(element, "axis",
                                   "axis '" + axis + "' of <" + kind + "> does not exist in a " +
                                       std::to_string(context.dimension) + "D case");
        continue;
      }
      if (const auto [existing, inserted] = axis_owner.emplace(boundary.axis, element); !inserted) {
        context.error_at_attribute(element, "axis",
                                   "axis '" + axis + "' already has a boundary: <" +
                                       existing->second->Name() + "> on line " +
                                       std::to_string(context.where(existing->second).line));
        continue;
      }
    } else {
      continue;  // unknown: reported by the structure check
    }
    model.boundaries.push_back(std::move(boundary));
  }
  // What the ghost code cannot do with a wall (the wall registry's checks, particles/boundary.hpp).
  check_boundaries(model.boundaries, context.dimension, model.domain_lower.data(),
                   model.domain_upper.data(), context.diagnostics());
}

void add_fetch_function(const Element* root, CaseContext& context, Model& model) {
  if (context.dimension != 2) return;
  std::vector<Shape> walls;
  for (const Boundary& boundary : model.boundaries)
    if (boundary.kind == Boundary::Kind::Wall) walls.push_back(boundary.shape);
  model.data_functions.push_back({"fetch", make_fetch_function(std::move(walls)), {}, context.where(root)});
}

}  // namespace seiche::case_reader
