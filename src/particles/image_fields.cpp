/// \file
/// \brief The image fields of the ghosts (boundary.hpp, GhostBoundary::ImageFields): what each
/// ghost's image is, as opposed to what it copies from its source. They serve the pair terms
/// image_j, image_offset_j and own_image_ij (docs/expressions.md, "Wall images").
#include "seiche/particles/boundary.hpp"

#include <algorithm>

#include "image_map.hpp"

namespace seiche {

bool GhostBoundary::is_image_field(FieldId field) const {
  return field >= 0 && (field == image_fields_.reflected || field == image_fields_.offset ||
                        field == image_fields_.source_id);
}

namespace {

bool has_shift(const double* shift, int dimension) {
  for (int a = 0; a < dimension; ++a)
    if (shift[a] != 0.0) return true;
  return false;
}

}  // namespace

void GhostBoundary::refresh_image_field(ParticleStore& store, FieldId field) const {
  const std::size_t real = store.real_count();
  const std::size_t ghosts = std::min(images_.size(), store.ghost_count());
  const int d = dimension_;
  if (field == image_fields_.reflected || field == image_fields_.source_id) {
    const bool id = field == image_fields_.source_id;
    const std::uint64_t* ids = store.ids();
    double* value = store.component(field, 0);
    for (std::size_t g = 0; g < ghosts; ++g) {
      const Image& image = images_[g];
      value[real + g] = !image.reflected ? 0.0 : id ? static_cast<double>(ids[image.source]) : 1.0;
    }
    return;
  }
  const double* x[3] = {nullptr, nullptr, nullptr};
  double* offset[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < d; ++a) {
    x[a] = store.component(store.position(), a);
    offset[a] = store.component(field, a);
  }
  for (std::size_t g = 0; g < ghosts; ++g) {
    const Image& image = images_[g];
    double source[3] = {0, 0, 0};
    for (int a = 0; a < d; ++a) source[a] = x[a][image.source];
    const bool shifted = has_shift(image.shift, d);
    for (int a = 0; a < d; ++a) {
      if (!image.reflected) {
        offset[a][real + g] = 0.0;
        continue;
      }
      // The ghost's position as refresh computes it, minus the source side: the source itself
      // (exactly x_ghost - x_source, the difference of two stored positions), or its periodic
      // copy source + T (the position that copy has as a ghost: T + 1 * x).
      const double ghost = mapped_coordinate(image.linear, image.offset, a, source, d);
      const double source_side = shifted ? image.shift[a] + source[a] : source[a];
      offset[a][real + g] = ghost - source_side;
    }
  }
}

}  // namespace seiche
