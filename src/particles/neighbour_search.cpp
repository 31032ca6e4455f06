/// \file
/// \brief Neighbour lists by cell-linked search: all particles (real and ghost) are counting-
/// sorted into cells max R wide, positions and radii are gathered in cell order, and each real
/// particle scans the 3^d cells around its own (in 2D: three contiguous runs of three cells)
/// with the vectorised selection of candidate_scan.hpp. Rows are written per thread (thread 0
/// straight into the list), sorted by j (insertion sort, skipped when the candidates came in
/// increasing j, as they do in a store sorted by cell), then concatenated into the CSR list.
/// Candidate lists (the skin) are built the same way with the reach widened by the skin, and
/// filtered into exact lists.
#include "seiche/particles/neighbour_search.hpp"

#include "candidate_scan.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>

namespace seiche {
namespace {

/// Cells are widened by this relative margin over the largest radius, far above the rounding
/// of (x - lower) / width (a few ulps of the cell coordinate), so no pair closer than the
/// largest radius can land two cells apart.
constexpr double cell_margin = 1e-6;

void insertion_sort(std::uint32_t* first, std::uint32_t* last) {
  for (std::uint32_t* p = first + 1; p < last; ++p) {
    const std::uint32_t value = *p;
    std::uint32_t* q = p;
    for (; q > first && *(q - 1) > value; --q) *q = *(q - 1);
    *q = value;
  }
}

int thread_count(int requested) {
  return requested > 0 ? requested : omp_get_max_threads();
}

}  // namespace

NeighbourSearch::NeighbourSearch(int dimension) : dimension_(dimension) {}

void NeighbourSearch::set_domain(const double* lower, const double* upper, const bool*) {
  for (int a = 0; a < dimension_; ++a) {
    lower_[a] = lower[a];
    upper_[a] = upper[a];
  }
  has_domain_ = true;
}

void NeighbourSearch::layout_grid(const double* const* coordinates, std::size_t count,
                                  double cell_width) {
  double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  for (int a = 0; a < dimension_; ++a) {
    const double* x = coordinates[a];
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (std::size_t k = 0; k < count; ++k) {
      low = std::min(low, x[k]);
      high = std::max(high, x[k]);
    }
    if (has_domain_) {
      low = std::max(low, lower_[a] - cell_width);
      high = std::min(high, upper_[a] + cell_width);
    }
    lower[a] = low <= high ? low : 0.0;
    upper[a] = low <= high ? high : 0.0;
  }
  grid_.layout(dimension_, lower, upper, cell_width, 4 * count + 64);
}

namespace {

/// The radii of the first `count` particles: the field, or `uniform` copies of one value.
const double* radii_of(const ParticleStore& store, FieldId radius_field, double uniform_radius,
                       std::size_t count, std::vector<double>& uniform) {
  if (radius_field >= 0) return store.component(radius_field, 0);
  uniform.assign(count, uniform_radius);
  return uniform.data();
}

double largest(const double* values, std::size_t count) {
  double result = 0.0;
  for (std::size_t k = 0; k < count; ++k) result = std::max(result, values[k]);
  return result;
}

/// The runs of points (contiguous in cell order) a particle in `cell` scans: the 3^(d-1) rows of
/// three adjacent cells around it (cells along axis 0 are contiguous), clipped to the grid.
struct CandidateRuns {
  std::uint32_t begin[9], end[9];
  int count = 0;
  std::size_t total() const {
    std::size_t sum = 0;
    for (int r = 0; r < count; ++r) sum += end[r] - begin[r];
    return sum;
  }
};

CandidateRuns candidate_runs(const CellGrid& grid, std::uint32_t cell) {
  const int nx = grid.cells_along(0), ny = grid.cells_along(1), nz = grid.cells_along(2);
  const int cx = static_cast<int>(cell % nx);
  const int cy = static_cast<int>((cell / nx) % ny);
  const int cz = static_cast<int>(cell / (static_cast<std::size_t>(nx) * ny));
  const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx - 1);
  const std::uint32_t* start = grid.cell_starts().data();
  CandidateRuns runs;
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz - 1); ++z)
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y) {
      const std::size_t base = (static_cast<std::size_t>(z) * ny + y) * nx;
      runs.begin[runs.count] = start[base + x0];
      runs.end[runs.count] = start[base + x1 + 1];
      ++runs.count;
    }
  return runs;
}

/// Grows `buffer` so that it holds at least `needed` entries (doubling, so a build grows it a
/// few times at most; a rebuild of a similar list does not grow it at all).
void ensure_room(std::vector<std::uint32_t>& buffer, std::size_t needed) {
  if (needed > buffer.size()) buffer.resize(std::max(2 * buffer.size(), needed + 4096));
}

}  // namespace

void NeighbourSearch::sort(ParticleStore& store, FieldId radius_field, double uniform_radius) {
  const std::size_t real = store.real_count();
  const double* radius = radii_of(store, radius_field, uniform_radius, real, uniform_radii_);
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) coordinates[a] = store.component(store.position(), a);
  layout_grid(coordinates, real, largest(radius, real) * (1.0 + cell_margin));
  std::vector<std::uint32_t> order;
  order.reserve(real);
  for (int s = 0; s < store.set_count(); ++s) {
    grid_.sort(coordinates, store.set_begin(s), store.set_end(s));
    order.insert(order.end(), grid_.sorted().begin(), grid_.sorted().end());
  }
  store.permute(order);
  has_candidates_ = false;
}

void NeighbourSearch::build(const ParticleStore& store, FieldId radius_field,
                            double uniform_radius) {
  const std::size_t total = store.size();
  const double* radius = radii_of(store, radius_field, uniform_radius, total, uniform_radii_);
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) coordinates[a] = store.component(store.position(), a);
  build_rows(coordinates, radius, total, store.real_count(), 0.0, list_);
  if (pair_filter_ != nullptr) pair_filter_->filter(store, radius, list_, thread_count(threads_));
  has_candidates_ = false;
}

namespace {

/// The end of a parallel row build, called by every thread of the team. Thread 0 has written
/// its rows (from particle 0 on) into rows.neighbours itself; thread t > 0 has written the rows
/// of the particles from `begin` on into `buffer` (`filled` entries). Every thread has written
/// its row lengths into rows.offsets[i + 1]. Once every thread is done, the lengths become CSR
/// offsets (one thread), then each thread t > 0 copies its rows into place after thread 0's.
/// (Thread 0 writing in place saves the copy of the whole list with one thread, half of it with
/// two; rows.neighbours keeps its capacity from build to build, so this allocates nothing in
/// steady state.)
void assemble_rows(NeighbourList& rows, const std::vector<std::uint32_t>& buffer,
                   std::size_t filled, std::size_t real, std::size_t begin, int me) {
#pragma omp barrier
#pragma omp single
  {
    for (std::size_t i = 0; i < real; ++i) rows.offsets[i + 1] += rows.offsets[i];
    rows.neighbours.resize(rows.offsets[real]);
  }
  if (me > 0 && filled > 0)
    std::memcpy(rows.neighbours.data() + rows.offsets[begin], buffer.data(),
                filled * sizeof(std::uint32_t));
}

}  // namespace

void NeighbourSearch::build_rows(const double* const* coordinates, const double* radius,
                                 std::size_t total, std::size_t real, double skin,
                                 NeighbourList& rows) {
  layout_grid(coordinates, total, (largest(radius, total) + skin) * (1.0 + cell_margin));
  grid_.sort(coordinates, 0, total);

  const int threads = thread_count(threads_);
  const std::uint32_t* sorted = grid_.sorted().data();
  for (int a = 0; a < dimension_; ++a) sorted_coordinates_[a].resize(total);
  sorted_radii_.resize(total);
  const auto count = static_cast<std::ptrdiff_t>(total);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    for (int a = 0; a < dimension_; ++a) sorted_coordinates_[a][k] = coordinates[a][sorted[k]];
    sorted_radii_[k] = radius[sorted[k]];
  }

  const candidate_scan::SelectFunction select = candidate_scan::select_function(dimension_);
  candidate_scan::SortedPoints points;
  for (int a = 0; a < dimension_; ++a) points.coordinates[a] = sorted_coordinates_[a].data();
  points.radii = sorted_radii_.data();
  points.index = sorted;
  rows.offsets.assign(real + 1, 0);
  if (thread_rows_.size() < static_cast<std::size_t>(threads)) thread_rows_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    const std::size_t begin = real * me / team, end = real * (me + 1) / team;
    // Thread 0 writes its rows in place, each other thread into its own buffer (which only ever
    // grows, so a rebuild allocates nothing); see assemble_rows.
    std::vector<std::uint32_t>& buffer = me == 0 ? rows.neighbours : thread_rows_[me];
    std::size_t filled = 0;
    const std::uint32_t* cells = grid_.cells().data();
    for (std::size_t i = begin; i < end; ++i) {
      const CandidateRuns runs = candidate_runs(grid_, cells[i]);
      ensure_room(buffer, filled + runs.total() + candidate_scan::row_slack);
      const double point[3] = {coordinates[0][i], dimension_ >= 2 ? coordinates[1][i] : 0.0,
                               dimension_ == 3 ? coordinates[2][i] : 0.0};
      std::uint32_t* row = buffer.data() + filled;
      std::size_t found = 0;
      std::uint32_t previous = 0;
      bool ordered = true;
      for (int r = 0; r < runs.count; ++r)
        found += select(point, radius[i], skin, points, runs.begin[r], runs.end[r], row + found,
                        previous, ordered);
      // Sorted already when the candidates came in increasing index (a store sorted by cell).
      if (!ordered) insertion_sort(row, row + found);
      rows.offsets[i + 1] = found;
      filled += found;
    }
    assemble_rows(rows, buffer, filled, real, begin, me);
  }
}

// --- the skin -------------------------------------------------------------------------------

double NeighbourSearch::skin_width(const ParticleStore& store, FieldId radius_field,
                                   double uniform_radius) const {
  if (radius_field < 0) return skin_fraction_ * uniform_radius;
  return skin_fraction_ * largest(store.component(radius_field, 0), store.real_count());
}

void NeighbourSearch::build_candidates(const ParticleStore& store, FieldId radius_field,
                                       const ImagePoints& images, double skin,
                                       double uniform_radius) {
  const std::size_t real = store.real_count(), total = real + images.count;
  const double* radius = radii_of(store, radius_field, uniform_radius, real, uniform_radii_);
  // The points the candidates are built from, kept for refine's displacement test: the real
  // particles, then the images (each with its source's radius).
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) {
    const double* x = store.component(store.position(), a);
    built_coordinates_[a].assign(x, x + real);
    built_coordinates_[a].insert(built_coordinates_[a].end(), images.coordinates[a],
                                 images.coordinates[a] + images.count);
    coordinates[a] = built_coordinates_[a].data();
  }
  built_radii_.assign(radius, radius + real);
  for (std::size_t c = 0; c < images.count; ++c) built_radii_.push_back(radius[images.source[c]]);
  build_rows(coordinates, built_radii_.data(), total, real, skin, candidates_);
  skin_ = skin;
  built_largest_radius_ = largest(built_radii_.data(), total);
  built_real_ = real;
  built_images_ = images.count;
  has_candidates_ = true;
  filter_candidates(store, radii_of(store, radius_field, uniform_radius, store.size(),
                                    uniform_radii_),
                    images);
}

bool NeighbourSearch::refine(const ParticleStore& store, FieldId radius_field,
                             const ImagePoints& images, double uniform_radius) {
  const std::size_t real = store.real_count();
  if (!has_candidates_ || real != built_real_ || images.count != built_images_) return false;
  const double* radius =
      radii_of(store, radius_field, uniform_radius, store.size(), uniform_radii_);
  const int d = dimension_;
  const double* x[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < d; ++a) x[a] = store.component(store.position(), a);
  const auto displacement_squared = [&](const double* const* now, std::size_t k,
                                        std::size_t built) {
    double squared = 0.0;
    for (int a = 0; a < d; ++a) {
      const double delta = now[a][k] - built_coordinates_[a][built];
      squared += delta * delta;
    }
    return squared;
  };
  // Maxima are exact and order-free, so the test is the same for any thread count.
  // (std::max drops a NaN, so finiteness is tracked on its own.)
  double real_moved = 0.0, image_moved = 0.0, growth = 0.0;
  bool finite = true;
  const auto reals = static_cast<std::ptrdiff_t>(real);
  const auto image_count = static_cast<std::ptrdiff_t>(images.count);
#pragma omp parallel for schedule(static) num_threads(thread_count(threads_)) \
    reduction(max : real_moved, growth) reduction(&& : finite) if (reals > 20000)
  for (std::ptrdiff_t k = 0; k < reals; ++k) {
    const double moved = displacement_squared(x, k, k), grown = radius[k] - built_radii_[k];
    finite = finite && std::isfinite(moved) && std::isfinite(grown);
    real_moved = std::max(real_moved, moved);
    growth = std::max(growth, grown);
  }
  for (std::ptrdiff_t c = 0; c < image_count; ++c) {
    const double moved = displacement_squared(images.coordinates, c, real + c);
    finite = finite && std::isfinite(moved);
    image_moved = std::max(image_moved, moved);
  }
  if (!finite) return false;
  real_moved = std::sqrt(real_moved);
  image_moved = std::sqrt(image_moved);
  const double guard = 1e-9 * (built_largest_radius_ + skin_);
  if (!(real_moved + std::max(real_moved, image_moved) + growth <= skin_ - guard)) return false;
  filter_candidates(store, radius, images);
  return true;
}

namespace {

/// The candidates [first, last) of a row that are within support of point i now, mapped to
/// store indices, appended to `out` in order; returns how many. A row is in increasing index:
/// the real particles (index < real, the store's own) come first and go through `real_filter`,
/// then the images.
template <int D>
std::size_t filter_row(const double* point, double radius_i, const std::uint32_t* first,
                       const std::uint32_t* last, const double* const* coordinates,
                       const double* radius, std::size_t real, const std::int32_t* slot,
                       candidate_scan::FilterFunction real_filter, std::uint32_t* out) {
  const std::uint32_t* images =
      std::partition_point(first, last, [real](std::uint32_t j) { return j < real; });
  std::size_t found = real_filter(point, radius_i, coordinates, radius, first, images, out);
  for (const std::uint32_t* k = images; k < last; ++k) {
    // An image: its store index, if it is a ghost now. Slots grow with the image index, so
    // the row stays in increasing j.
    const std::int32_t ghost = slot[*k - real];
    if (ghost < 0) continue;
    const auto j = static_cast<std::uint32_t>(real + ghost);
    const double squared = candidate_scan::squared_distance_to<D>(point, coordinates, j);
    out[found] = j;
    found += within_support(squared, radius_i, radius[j]) ? 1 : 0;
  }
  return found;
}

}  // namespace

void NeighbourSearch::filter_candidates(const ParticleStore& store, const double* radius,
                                        const ImagePoints& images) {
  const std::size_t real = store.real_count();
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dimension_; ++a) coordinates[a] = store.component(store.position(), a);
  const auto filter = dimension_ == 1   ? &filter_row<1>
                      : dimension_ == 2 ? &filter_row<2>
                                        : &filter_row<3>;
  const int threads = thread_count(threads_);
  list_.offsets.assign(real + 1, 0);
  if (thread_rows_.size() < static_cast<std::size_t>(threads)) thread_rows_.resize(threads);
  const std::uint64_t* offsets = candidates_.offsets.data();
  const std::uint32_t* candidates = candidates_.neighbours.data();
  const int d = dimension_;
  const candidate_scan::FilterFunction real_filter = candidate_scan::filter_function(d);
#pragma omp parallel num_threads(threads)
  {
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    const std::size_t begin = real * me / team, end = real * (me + 1) / team;
    std::vector<std::uint32_t>& buffer = me == 0 ? list_.neighbours : thread_rows_[me];
    std::size_t filled = 0;
    for (std::size_t i = begin; i < end; ++i) {
      ensure_room(buffer, filled + (offsets[i + 1] - offsets[i]) + candidate_scan::row_slack);
      const double point[3] = {coordinates[0][i], d >= 2 ? coordinates[1][i] : 0.0,
                               d == 3 ? coordinates[2][i] : 0.0};
      const std::size_t found =
          filter(point, radius[i], candidates + offsets[i], candidates + offsets[i + 1],
                 coordinates, radius, real, images.slot, real_filter, buffer.data() + filled);
      list_.offsets[i + 1] = found;
      filled += found;
    }
    assemble_rows(list_, buffer, filled, real, begin, me);
  }
  if (pair_filter_ != nullptr) pair_filter_->filter(store, radius, list_, threads);
}

}  // namespace seiche
