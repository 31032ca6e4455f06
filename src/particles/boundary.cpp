/// \file
/// \brief Ghost images for walls, mirror axes and periodic axes (the rules are in boundary.hpp),
/// their refresh, the confinement of particles that crossed a wall, and the visibility filter of
/// polygon walls (pair_visibility.hpp).
#include "seiche/particles/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "image_map.hpp"
#include "pair_visibility.hpp"
#include "seiche/particles/wall_shapes.hpp"
#include "wall_shape.hpp"

namespace seiche {
namespace {

std::string boundary_problem(const Boundary& boundary, int dimension, const double* lower,
                             const double* upper) {
  if (boundary.kind == Boundary::Kind::Wall) {
    const WallShapeEntry* entry = find_wall_shape(boundary.shape.kind);
    if (entry == nullptr) {
      std::string known;
      for (const WallShapeEntry& shape : wall_shapes())
        known += (known.empty() ? "<" : ", <") + std::string(shape.element) + ">";
      return "a wall must follow one of " + known + " (a region wall is not supported)";
    }
    return entry->problem(boundary.shape, dimension);
  }
  if (boundary.axis < 0 || boundary.axis >= dimension)
    return "axis " + std::to_string(boundary.axis) + " is not an axis of a " +
           std::to_string(dimension) + "D case";
  if (!(upper[boundary.axis] > lower[boundary.axis]))
    return "the domain has zero length along axis " + std::to_string(boundary.axis);
  return {};
}

void multiply(const double left[3][3], const double right[3][3], double result[3][3]) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      result[r][c] = left[r][0] * right[0][c] + left[r][1] * right[1][c] + left[r][2] * right[2][c];
}

}  // namespace

void check_boundaries(const std::vector<Boundary>& boundaries, int dimension,
                      const double* domain_lower, const double* domain_upper,
                      DiagnosticSink& sink) {
  for (const Boundary& boundary : boundaries) {
    const std::string problem = boundary_problem(boundary, dimension, domain_lower, domain_upper);
    if (!problem.empty()) sink.error(boundary.where, problem);
  }
}

GhostBoundary::GhostBoundary(const std::vector<Boundary>& boundaries, int dimension,
                             const double* domain_lower, const double* domain_upper)
    : dimension_(dimension) {
  for (int a = 0; a < dimension; ++a) {
    lower_[a] = domain_lower[a];
    upper_[a] = domain_upper[a];
  }
  for (const Boundary& boundary : boundaries) {
    if (!boundary_problem(boundary, dimension, domain_lower, domain_upper).empty()) continue;
    switch (boundary.kind) {
      case Boundary::Kind::Wall:
        add_wall(boundary);
        break;
      case Boundary::Kind::Periodic:
        if (std::find(periodic_axes_.begin(), periodic_axes_.end(), boundary.axis) ==
            periodic_axes_.end())
          periodic_axes_.push_back(boundary.axis);
        break;
      case Boundary::Kind::Mirror:
        planes_.push_back({boundary.axis, lower_[boundary.axis], +1.0});
        planes_.push_back({boundary.axis, upper_[boundary.axis], -1.0});
        break;
    }
  }
  std::sort(periodic_axes_.begin(), periodic_axes_.end());
  std::stable_sort(planes_.begin(), planes_.end(),
                   [](const Plane& a, const Plane& b) { return a.axis < b.axis; });
}

void GhostBoundary::add_wall(const Boundary& boundary) {
  walls::WallParts parts;
  find_wall_shape(boundary.shape.kind)->add(boundary.shape, dimension_, parts);
  for (const walls::Plane& plane : parts.planes)
    planes_.push_back({plane.axis, plane.position, plane.inward});
  for (auto& wall : parts.walls) {
    const int index = static_cast<int>(walls_.size());
    for (int ring = 0; ring < wall->ring_count(); ++ring) rings_.push_back({index, ring});
    if (wall->hiding_edges() != nullptr) hiding_.push_back(index);
    walls_.push_back(std::move(wall));
  }
}

GhostBoundary::Image GhostBoundary::compose(const Image& from, const double linear[3][3],
                                            const double offset[3]) {
  // The composition (linear, offset) o from: x -> linear (L x + o) + offset.
  Image image;
  image.source = from.source;
  image.reflected = from.reflected;
  std::copy(from.shift, from.shift + 3, image.shift);
  multiply(linear, from.linear, image.linear);
  for (int r = 0; r < 3; ++r)
    image.offset[r] = linear[r][0] * from.offset[0] + linear[r][1] * from.offset[1] +
                      linear[r][2] * from.offset[2] + offset[r];
  return image;
}

GhostBoundary::Image GhostBoundary::reflected_image(Image image, const Image& before) {
  // Before its first reflection a chain is periodic translations alone: linear = I, offset = T.
  if (!before.reflected) std::copy(before.offset, before.offset + 3, image.shift);
  image.reflected = true;
  return image;
}

namespace {

/// A tensor's image L T L^T (`tensor` and `image` row-major d x d): first the columns of L T,
/// each L times a column of T, then each row of the image, L times a row of L T (so
/// (L T L^T)[r][c] = sum_k (L T)[r][k] L[c][k]). Each product is mapped_coordinate's, so an axis
/// reflection flips signs exactly.
void map_tensor(const double linear[3][3], const double* tensor, double* image, int d) {
  double left[9];  // L T
  for (int c = 0; c < d; ++c) {
    double column[3] = {0, 0, 0};
    for (int k = 0; k < d; ++k) column[k] = tensor[k * d + c];
    for (int r = 0; r < d; ++r) left[r * d + c] = mapped_coordinate(linear, kNoOffset, r, column, d);
  }
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) image[r * d + c] = mapped_coordinate(linear, kNoOffset, c, left + r * d, d);
}

}  // namespace

namespace {

double largest_real_radius(const ParticleStore& store, FieldId radius_field,
                           double uniform_radius) {
  if (radius_field < 0) return uniform_radius;
  const double* radius = store.component(radius_field, 0);
  double largest = 0.0;
  for (std::size_t k = 0; k < store.real_count(); ++k) largest = std::max(largest, radius[k]);
  return largest;
}

}  // namespace

void GhostBoundary::rebuild(ParticleStore& store, FieldId radius_field, double uniform_radius,
                            double margin) {
  const double largest = largest_real_radius(store, radius_field, uniform_radius);
  for (auto& wall : walls_) wall->fit(largest + std::max(margin, 0.0));
  walk(store, largest, std::max(margin, 0.0),
       true);  // cannot fail: every image of reach Rmax is one of reach Rmax + margin
  built_real_ = store.real_count();
  place_ghosts(store, Fill::EveryField, radius_field);
}

bool GhostBoundary::follow(ParticleStore& store, FieldId radius_field, double uniform_radius,
                           Fill fill) {
  if (store.real_count() != built_real_) return false;
  const double largest = largest_real_radius(store, radius_field, uniform_radius);
  for (auto& wall : walls_) wall->fit(largest);
  if (!walk(store, largest, 0.0, false)) return false;
  place_ghosts(store, fill, radius_field);
  return true;
}

void GhostBoundary::place_ghosts(ParticleStore& store, Fill fill, FieldId radius_field) {
  const std::size_t real = store.real_count(), count = candidates_.size();
  images_.clear();
  slots_.assign(count, -1);
  candidate_sources_.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    candidate_sources_[c] = candidates_[c].image.source;
    if (!is_ghost_[c]) continue;
    slots_[c] = static_cast<std::int32_t>(images_.size());
    images_.push_back(candidates_[c].image);
  }
  store.resize_ghosts(images_.size());
  std::uint64_t* ids = store.mutable_ids();
  for (std::size_t g = 0; g < images_.size(); ++g) ids[real + g] = ids[images_[g].source];
  std::vector<FieldId> fields;
  if (fill == Fill::EveryField) {
    for (FieldId f = 0; f < store.field_count(); ++f) fields.push_back(f);
  } else {
    fields.push_back(store.position());
    if (radius_field >= 0 && radius_field != store.position()) fields.push_back(radius_field);
  }
  refresh(store, fields);

  const double* x[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) x[a] = store.component(store.position(), a);
  for (int a = 0; a < 3; ++a) candidate_coordinates_[a].resize(a < dimension_ ? count : 0);
  for (std::size_t c = 0; c < count; ++c) {
    const Image& image = candidates_[c].image;
    double source[3] = {0, 0, 0};
    for (int a = 0; a < dimension_; ++a) source[a] = x[a][image.source];
    for (int a = 0; a < dimension_; ++a)
      candidate_coordinates_[a][c] =
          mapped_coordinate(image.linear, image.offset, a, source, dimension_);
  }
}

ImagePoints GhostBoundary::candidate_points() const {
  ImagePoints points;
  points.count = candidates_.size();
  for (int a = 0; a < dimension_; ++a) points.coordinates[a] = candidate_coordinates_[a].data();
  points.source = candidate_sources_.data();
  points.slot = slots_.data();
  return points;
}

void GhostBoundary::refresh(ParticleStore& store, const std::vector<FieldId>& fields) const {
  const std::size_t real = store.real_count();
  const auto ghosts = static_cast<std::ptrdiff_t>(std::min(images_.size(), store.ghost_count()));
  const int d = dimension_;
  for (FieldId field : fields) {
    if (is_image_field(field)) {
      refresh_image_field(store, field);
      continue;
    }
    if (store.field_type(field) == FieldType::Scalar) {
      double* value = store.component(field, 0);
      for (std::ptrdiff_t g = 0; g < ghosts; ++g) value[real + g] = value[images_[g].source];
      continue;
    }
    if (store.field_type(field) == FieldType::Tensor) {
      refresh_tensor(store, field);
      continue;
    }
    const bool is_position = field == store.position();
    double* component[3] = {nullptr, nullptr, nullptr};
    for (int c = 0; c < d; ++c) component[c] = store.component(field, c);
#pragma omp parallel for schedule(static) if (ghosts > 20000)
    for (std::ptrdiff_t g = 0; g < ghosts; ++g) {
      const Image& image = images_[g];
      double source[3] = {0, 0, 0};
      for (int c = 0; c < d; ++c) source[c] = component[c][image.source];
      for (int r = 0; r < d; ++r)
        component[r][real + g] =
            mapped_coordinate(image.linear, is_position ? image.offset : kNoOffset, r, source, d);
    }
  }
}

void GhostBoundary::refresh_tensor(ParticleStore& store, FieldId field) const {
  const std::size_t real = store.real_count();
  const auto ghosts = static_cast<std::ptrdiff_t>(std::min(images_.size(), store.ghost_count()));
  const int d = dimension_, count = d * d;
  double* component[9] = {};
  for (int c = 0; c < count; ++c) component[c] = store.component(field, c);
#pragma omp parallel for schedule(static) if (ghosts > 20000)
  for (std::ptrdiff_t g = 0; g < ghosts; ++g) {
    const Image& image = images_[g];
    double source[9] = {}, mapped[9] = {};
    for (int c = 0; c < count; ++c) source[c] = component[c][image.source];
    map_tensor(image.linear, source, mapped, d);
    for (int c = 0; c < count; ++c) component[c][real + g] = mapped[c];
  }
}

std::size_t GhostBoundary::confine(ParticleStore& store, FieldId velocity_field,
                                   std::size_t* reflected) const {
  const std::size_t real = store.real_count();
  double* x[3] = {nullptr, nullptr, nullptr};
  double* v[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) {
    x[a] = store.component(store.position(), a);
    if (velocity_field >= 0) v[a] = store.component(velocity_field, a);
  }
  std::size_t moved = 0, pushed_back = 0;
  for (std::size_t k = 0; k < real; ++k) {
    bool changed = false, pushed = false;
    for (int axis : periodic_axes_) {
      const double period = upper_[axis] - lower_[axis];
      if (x[axis][k] < lower_[axis]) {
        x[axis][k] += period;
        changed = true;
      } else if (x[axis][k] >= upper_[axis]) {
        x[axis][k] -= period;
        changed = true;
      }
    }
    for (const Plane& plane : planes_) {
      if ((x[plane.axis][k] - plane.position) * plane.inward < 0.0) {
        x[plane.axis][k] = 2.0 * plane.position - x[plane.axis][k];
        if (v[plane.axis]) v[plane.axis][k] = -v[plane.axis][k];
        changed = pushed = true;
      }
    }
    for (const auto& wall : walls_) {
      double point[2] = {x[0][k], x[1][k]};
      double velocity[2] = {v[0] ? v[0][k] : 0.0, v[1] ? v[1][k] : 0.0};
      if (!wall->confine(point, v[0] ? velocity : nullptr)) continue;
      for (int a = 0; a < 2; ++a) {
        x[a][k] = point[a];
        if (v[a]) v[a][k] = velocity[a];
      }
      changed = pushed = true;
    }
    pushed_back += pushed ? 1 : 0;
    moved += changed ? 1 : 0;
  }
  if (reflected) *reflected = pushed_back;
  return moved;
}

double GhostBoundary::wall_distance(const double* point) const {
  double distance = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (const Plane& plane : planes_) {
    distance = std::max(distance, (plane.position - point[plane.axis]) * plane.inward);
    any = true;
  }
  for (const auto& wall : walls_) {
    distance = std::max(distance, wall->signed_distance(point));
    any = true;
  }
  return any ? distance : -std::numeric_limits<double>::infinity();
}

void GhostBoundary::filter(const ParticleStore& store, const double* radius, NeighbourList& list,
                           int threads) const {
  std::vector<walls::HidingWall> hiding;
  for (int w : hiding_) hiding.push_back({walls_[w]->hiding_edges()});
  std::vector<walls::GhostOrigin> made(std::min(images_.size(), store.ghost_count()));
  for (std::size_t g = 0; g < made.size(); ++g) {
    const Image& image = images_[g];
    made[g].wall = image.wall;
    made[g].source = image.source;
  }
  walls::drop_hidden_pairs(hiding, made, store, radius, list, threads);
}

}  // namespace seiche
