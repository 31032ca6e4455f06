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

constexpr double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr double no_offset[3] = {0, 0, 0};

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
    for (int r = 0; r < d; ++r) left[r * d + c] = mapped_coordinate(linear, no_offset, r, column, d);
  }
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) image[r * d + c] = mapped_coordinate(linear, no_offset, c, left + r * d, d);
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
  place_ghosts(store);
}

bool GhostBoundary::follow(ParticleStore& store, FieldId radius_field, double uniform_radius) {
  if (store.real_count() != built_real_) return false;
  const double largest = largest_real_radius(store, radius_field, uniform_radius);
  for (auto& wall : walls_) wall->fit(largest);
  if (!walk(store, largest, 0.0, false)) return false;
  place_ghosts(store);
  return true;
}

template <typename Decide, typename Listed, typename Move>
bool GhostBoundary::walk_ring(const ParticleStore& store, std::size_t r, int operation,
                              double largest_radius, double reach, bool create, Decide& decide,
                              Listed& listed, Move& move_listed) {
  const walls::ClosestPointWall& wall = *walls_[rings_[r].wall];
  const int ring = rings_[r].ring;
  const double* x[2] = {store.component(store.position(), 0), store.component(store.position(), 1)};
  for (std::size_t k = 0; k < store.real_count(); ++k) {
    const double point[2] = {x[0][k], x[1][k]};
    const bool is_listed = listed(k, operation);
    // Nothing to decide far from the ring (for a new candidate, or a ghost), unless a candidate
    // of this point must be moved.
    if (wall.surely_beyond(ring, point, create ? reach : largest_radius) && !is_listed) continue;
    const walls::WallPoint closest = wall.closest(ring, point, reach);
    const bool on_inner_side = closest.signed_distance <= 0.0;
    const bool ghost = !wall.surely_beyond(ring, point, largest_radius) && on_inner_side &&
                       -closest.signed_distance < largest_radius;
    const bool candidate = on_inner_side && -closest.signed_distance < reach;
    // The mirror through p: x -> x - 2 ((x - p).n) n, i.e. linear = I - 2 n n^T,
    // offset = 2 (p.n) n (= 2p - x, as x - p is along n).
    const auto reflection = [&] {
      const double* n = closest.normal;
      const double p_dot_n = closest.point[0] * n[0] + closest.point[1] * n[1];
      double reflect[3][3];
      std::copy(&identity[0][0], &identity[0][0] + 9, &reflect[0][0]);
      double offset[3] = {0, 0, 0};
      for (int row = 0; row < 2; ++row) {
        for (int c = 0; c < 2; ++c) reflect[row][c] -= 2.0 * n[row] * n[c];
        offset[row] = 2.0 * p_dot_n * n[row];
      }
      Image before{static_cast<std::uint32_t>(k), {}, {0, 0, 0}};
      std::copy(&identity[0][0], &identity[0][0] + 9, &before.linear[0][0]);
      Image image = reflected_image(compose(before, reflect, offset), before);
      image.wall = rings_[r].wall;
      std::copy(closest.edges, closest.edges + 2, image.wall_edges);
      std::copy(closest.point, closest.point + 2, image.wall_point);
      return image;
    };
    if (is_listed) move_listed(reflection());  // the mirror where the source is now
    if (!decide(k, operation, ghost, candidate, reflection)) return false;
  }
  return true;
}

bool GhostBoundary::walk(const ParticleStore& store, double largest_radius, double margin,
                         bool create) {
  const std::size_t real = store.real_count();
  const double reach = largest_radius + margin;
  if (create) {
    candidates_.clear();
    is_ghost_.clear();
  }
  const double* x[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) x[a] = store.component(store.position(), a);

  // The points each step acts on: the real particles (p < real, identity map) and the
  // candidates made so far (p >= real: candidates_[p - real]); a point is a ghost-maker only if
  // it is real or a ghost itself.
  const auto point_image = [&](std::size_t p) {
    if (p >= real) return candidates_[p - real].image;
    Image self{static_cast<std::uint32_t>(p), {}, {0, 0, 0}};
    std::copy(&identity[0][0], &identity[0][0] + 9, &self.linear[0][0]);
    return self;
  };
  const auto coordinate_of = [&](std::size_t p, int axis) {
    if (p < real) return x[axis][p];
    const Image& image = candidates_[p - real].image;
    double source[3] = {0, 0, 0};
    for (int a = 0; a < dimension_; ++a) source[a] = x[a][image.source];
    return mapped_coordinate(image.linear, image.offset, axis, source, dimension_);
  };
  const auto makes_ghosts = [&](std::size_t p) { return p < real || is_ghost_[p - real] != 0; };

  // Candidates are visited in the order they were made; `cursor` is the next one.
  std::size_t cursor = 0;
  // One decision of the rules for point p and `operation`: `ghost` with reach Rmax,
  // `candidate` with reach Rmax + margin (creating only). Returns false when a ghost is due
  // that is not a candidate. `make` gives the image (called when one is made).
  const auto decide = [&](std::size_t p, int operation, bool ghost, bool candidate,
                          const auto& make) {
    bool exists;
    if (create) {
      exists = candidate;
      if (exists) {
        candidates_.push_back({make(), static_cast<std::uint32_t>(p), operation});
        is_ghost_.push_back(0);
      }
    } else {
      exists = cursor < candidates_.size() && candidates_[cursor].parent == p &&
               candidates_[cursor].operation == operation;
    }
    if (!exists) return !ghost;
    is_ghost_[cursor++] = ghost ? 1 : 0;
    return true;
  };

  int operation = 0;
  for (int axis : periodic_axes_) {
    const double period = upper_[axis] - lower_[axis];
    double offset_up[3] = {0, 0, 0}, offset_down[3] = {0, 0, 0};
    offset_up[axis] = period;
    offset_down[axis] = -period;
    const std::size_t existing = real + cursor;
    for (std::size_t p = 0; p < existing; ++p) {
      const double c = coordinate_of(p, axis);
      const bool maker = makes_ghosts(p);
      const double below = c - lower_[axis], above = upper_[axis] - c;
      if (!decide(p, operation, maker && below < largest_radius, below < reach,
                  [&] { return compose(point_image(p), identity, offset_up); }))
        return false;
      if (!decide(p, operation + 1, maker && above < largest_radius, above < reach,
                  [&] { return compose(point_image(p), identity, offset_down); }))
        return false;
    }
    operation += 2;
  }
  for (std::size_t first = 0; first < planes_.size();) {
    const int axis = planes_[first].axis;
    std::size_t last = first;
    while (last < planes_.size() && planes_[last].axis == axis) ++last;
    const std::size_t existing = real + cursor;
    for (std::size_t p = 0; p < existing; ++p) {
      const double c = coordinate_of(p, axis);
      const bool maker = makes_ghosts(p);
      for (std::size_t k = first; k < last; ++k) {
        const Plane& plane = planes_[k];
        const double inside = (c - plane.position) * plane.inward;
        const bool ghost = maker && inside >= 0.0 && inside < largest_radius;
        const bool candidate = inside >= 0.0 && inside < reach;
        const auto reflection = [&] {
          double reflect[3][3];
          std::copy(&identity[0][0], &identity[0][0] + 9, &reflect[0][0]);
          reflect[axis][axis] = -1.0;
          double offset[3] = {0, 0, 0};
          offset[axis] = 2.0 * plane.position;
          const Image before = point_image(p);
          return reflected_image(compose(before, reflect, offset), before);
        };
        if (!decide(p, operation + static_cast<int>(k), ghost, candidate, reflection))
          return false;
      }
    }
    first = last;
  }
  operation += static_cast<int>(planes_.size());
  const auto listed = [&](std::size_t p, int op) {
    return !create && cursor < candidates_.size() && candidates_[cursor].parent == p &&
           candidates_[cursor].operation == op;
  };
  const auto move_listed = [&](const Image& image) { candidates_[cursor].image = image; };
  for (std::size_t r = 0; r < rings_.size(); ++r, ++operation)
    if (!walk_ring(store, r, operation, largest_radius, reach, create, decide, listed, move_listed))
      return false;
  return cursor == candidates_.size();
}

void GhostBoundary::place_ghosts(ParticleStore& store) {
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
  std::vector<FieldId> every_field(store.field_count());
  for (FieldId f = 0; f < store.field_count(); ++f) every_field[f] = f;
  refresh(store, every_field);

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
            mapped_coordinate(image.linear, is_position ? image.offset : no_offset, r, source, d);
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
  for (int w : hiding_) hiding.push_back({w, walls_[w]->hiding_edges()});
  std::vector<walls::GhostWallPoint> made(std::min(images_.size(), store.ghost_count()));
  for (std::size_t g = 0; g < made.size(); ++g) {
    const Image& image = images_[g];
    made[g].wall = image.wall;
    std::copy(image.wall_edges, image.wall_edges + 2, made[g].edges);
    std::copy(image.wall_point, image.wall_point + 2, made[g].point);
  }
  walls::drop_hidden_pairs(hiding, made, store, radius, list, threads);
}

}  // namespace seiche
