#include "support/stream_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seiche::test_support {
namespace {

/// Wendland C2 shape without its normalisation (Shepard divides it out); q = 2 r / R in [0, 2].
double wendland_shape(double distance, double support_radius) {
  const double q = 2.0 * distance / support_radius;
  if (q >= 2.0) return 0.0;
  const double one_minus = 1.0 - 0.5 * q;
  return one_minus * one_minus * one_minus * one_minus * (2.0 * q + 1.0);
}

struct Neighbour {
  int di, dj;
};
constexpr Neighbour kFaces[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

/// The FV Poisson operator of stream_function: (A psi)_c = sum over faces of
/// coefficient * (psi_c - psi_n), coefficient 1 towards a wet cell and 2 towards the shore
/// (psi = 0 on the face, half a cell away); symmetric positive definite on the wet cells.
void apply_operator(const GridScalarField& field, const std::vector<double>& psi,
                    std::vector<double>& out) {
  const RegularGrid& grid = field.grid;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t c = grid.index(i, j);
      if (!field.wet[c]) {
        out[c] = 0.0;
        continue;
      }
      double sum = 0.0;
      for (const auto& face : kFaces) {
        const int ni = i + face.di, nj = j + face.dj;
        const bool neighbour_wet =
            ni >= 0 && nj >= 0 && ni < grid.nx && nj < grid.ny && field.wet[grid.index(ni, nj)];
        sum += neighbour_wet ? psi[c] - psi[grid.index(ni, nj)] : 2.0 * psi[c];
      }
      out[c] = sum;
    }
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += a[k] * b[k];
  return sum;
}

}  // namespace

GridVectorField interpolate_to_grid(std::span<const double> x, std::span<const double> y,
                                    std::span<const double> value_x,
                                    std::span<const double> value_y, const RegularGrid& grid,
                                    double support_radius,
                                    const std::function<bool(double, double)>& inside) {
  const std::size_t n = x.size();
  if (y.size() != n || value_x.size() != n || value_y.size() != n || !(support_radius > 0.0))
    throw std::invalid_argument("interpolate_to_grid needs equal-sized spans and a radius > 0");
  GridVectorField field{grid, std::vector<std::uint8_t>(grid.size(), 0),
                        std::vector<double>(grid.size(), 0.0),
                        std::vector<double>(grid.size(), 0.0)};
  std::vector<double> weight_sum(grid.size(), 0.0);
  const int reach = static_cast<int>(std::ceil(support_radius / grid.spacing)) + 1;
  for (std::size_t p = 0; p < n; ++p) {
    const int ci = static_cast<int>(std::floor((x[p] - grid.origin_x) / grid.spacing));
    const int cj = static_cast<int>(std::floor((y[p] - grid.origin_y) / grid.spacing));
    for (int j = std::max(0, cj - reach); j <= std::min(grid.ny - 1, cj + reach); ++j)
      for (int i = std::max(0, ci - reach); i <= std::min(grid.nx - 1, ci + reach); ++i) {
        const double distance = std::hypot(grid.centre_x(i) - x[p], grid.centre_y(j) - y[p]);
        const double weight = wendland_shape(distance, support_radius);
        if (weight <= 0.0) continue;
        const std::size_t c = grid.index(i, j);
        weight_sum[c] += weight;
        field.x[c] += weight * value_x[p];
        field.y[c] += weight * value_y[p];
      }
  }
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t c = grid.index(i, j);
      const bool wet =
          weight_sum[c] > 0.0 && (!inside || inside(grid.centre_x(i), grid.centre_y(j)));
      field.wet[c] = wet ? 1 : 0;
      field.x[c] = wet ? field.x[c] / weight_sum[c] : 0.0;
      field.y[c] = wet ? field.y[c] / weight_sum[c] : 0.0;
    }
  return field;
}

GridScalarField stream_function(const GridVectorField& transport) {
  const RegularGrid& grid = transport.grid;
  if (transport.wet.size() != grid.size() || transport.x.size() != grid.size() ||
      transport.y.size() != grid.size())
    throw std::invalid_argument("stream_function: field sizes do not match the grid");
  GridScalarField psi{grid, transport.wet, std::vector<double>(grid.size(), 0.0),
                      find_islands(transport)};
  // psi on each dry cell's faces: 0 on the outer land, the island's value around an island.
  std::vector<double> shore_value(grid.size(), 0.0);
  for (const Island& island : psi.islands)
    for (std::size_t c : island.cells) shore_value[c] = island.psi;
  // Right-hand side: -dx * sum over faces of g . n_out with g = (-q_y, q_x), the face value being
  // the mean of the two cells (the wet cell's own value on a shore face), plus 2 psi_shore for
  // each shore face (the Dirichlet value half a cell away, as in apply_operator).
  std::vector<double> rhs(grid.size(), 0.0);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t c = grid.index(i, j);
      if (!transport.wet[c]) continue;
      double outflow = 0.0, dirichlet = 0.0;
      for (const auto& face : kFaces) {
        const int ni = i + face.di, nj = j + face.dj;
        const bool neighbour_wet =
            ni >= 0 && nj >= 0 && ni < grid.nx && nj < grid.ny && transport.wet[grid.index(ni, nj)];
        const std::size_t n = neighbour_wet ? grid.index(ni, nj) : c;
        const bool on_grid = ni >= 0 && nj >= 0 && ni < grid.nx && nj < grid.ny;
        if (!neighbour_wet && on_grid) dirichlet += 2.0 * shore_value[grid.index(ni, nj)];
        const double gx = -0.5 * (transport.y[c] + transport.y[n]);
        const double gy = 0.5 * (transport.x[c] + transport.x[n]);
        outflow += gx * face.di + gy * face.dj;
      }
      rhs[c] = -grid.spacing * outflow + dirichlet;
    }
  // Conjugate gradients (the operator is SPD on the wet cells; dry rows are zero in and out).
  std::vector<double>& solution = psi.values;
  std::vector<double> residual = rhs, direction = rhs, image(grid.size(), 0.0);
  const double rhs_norm = std::sqrt(dot(rhs, rhs));
  double residual_squared = dot(residual, residual);
  const std::size_t max_iterations = 20 * grid.size() + 100;
  for (std::size_t iteration = 0; iteration < max_iterations; ++iteration) {
    if (std::sqrt(residual_squared) <= 1e-12 * rhs_norm || residual_squared == 0.0) break;
    apply_operator(psi, direction, image);
    const double step = residual_squared / dot(direction, image);
    for (std::size_t k = 0; k < solution.size(); ++k) {
      solution[k] += step * direction[k];
      residual[k] -= step * image[k];
    }
    const double next_squared = dot(residual, residual);
    for (std::size_t k = 0; k < solution.size(); ++k)
      direction[k] = residual[k] + next_squared / residual_squared * direction[k];
    residual_squared = next_squared;
  }
  return psi;
}

namespace {
/// max |psi| over the wet cells.
double largest_magnitude(const GridScalarField& psi) {
  double largest = 0.0;
  for (std::size_t c = 0; c < psi.grid.size(); ++c)
    if (psi.wet[c]) largest = std::max(largest, std::abs(psi.values[c]));
  return largest;
}
}  // namespace

std::vector<Gyre> find_gyres(const GridScalarField& psi, double significance) {
  const RegularGrid& grid = psi.grid;
  const double largest = largest_magnitude(psi);
  std::vector<Gyre> gyres;
  if (largest == 0.0) return gyres;
  const double threshold = significance * largest;
  std::vector<std::uint8_t> visited(grid.size(), 0);
  std::vector<std::size_t> stack;
  for (int sign : {+1, -1})
    for (std::size_t seed = 0; seed < grid.size(); ++seed) {
      if (visited[seed] || !psi.wet[seed] || sign * psi.values[seed] <= threshold) continue;
      Gyre gyre;
      gyre.sign = sign;
      stack.assign(1, seed);
      visited[seed] = 1;
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        ++gyre.cells;
        const int i = static_cast<int>(c % static_cast<std::size_t>(grid.nx));
        const int j = static_cast<int>(c / static_cast<std::size_t>(grid.nx));
        if (sign * psi.values[c] > sign * gyre.extremum) {
          gyre.extremum = psi.values[c];
          gyre.x = grid.centre_x(i);
          gyre.y = grid.centre_y(j);
        }
        for (const auto& face : kFaces) {
          const int ni = i + face.di, nj = j + face.dj;
          if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) continue;
          const std::size_t n = grid.index(ni, nj);
          if (visited[n] || !psi.wet[n] || sign * psi.values[n] <= threshold) continue;
          visited[n] = 1;
          stack.push_back(n);
        }
      }
      gyres.push_back(gyre);
    }
  std::sort(gyres.begin(), gyres.end(), [](const Gyre& a, const Gyre& b) {
    return std::abs(a.extremum) > std::abs(b.extremum);
  });
  return gyres;
}

std::vector<Gyre> find_prominent_gyres(const GridScalarField& psi, double fraction) {
  const RegularGrid& grid = psi.grid;
  const double largest = largest_magnitude(psi);
  std::vector<Gyre> gyres;
  if (largest == 0.0) return gyres;
  for (int sign : {+1, -1}) {
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < grid.size(); ++c)
      if (psi.wet[c] && sign * psi.values[c] > 0) order.push_back(c);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return sign * psi.values[a] > sign * psi.values[b];
    });
    // Union-find over the flooded cells; each root holds its region's peak cell and size.
    constexpr std::size_t kDry = static_cast<std::size_t>(-1);
    std::vector<std::size_t> parent(grid.size(), kDry), peak(grid.size(), 0), size(grid.size(), 0);
    auto root = [&](std::size_t c) {
      while (parent[c] != c) c = parent[c] = parent[parent[c]];
      return c;
    };
    auto keep = [&](std::size_t top, double prominence, std::size_t cells) {
      if (prominence < fraction * largest) return;
      const int i = static_cast<int>(top % static_cast<std::size_t>(grid.nx));
      const int j = static_cast<int>(top / static_cast<std::size_t>(grid.nx));
      gyres.push_back({sign, psi.values[top], grid.centre_x(i), grid.centre_y(j), cells});
    };
    for (std::size_t c : order) {
      parent[c] = c;
      peak[c] = c;
      size[c] = 1;
      const int i = static_cast<int>(c % static_cast<std::size_t>(grid.nx));
      const int j = static_cast<int>(c / static_cast<std::size_t>(grid.nx));
      for (const auto& face : kFaces) {
        const int ni = i + face.di, nj = j + face.dj;
        if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) continue;
        const std::size_t n = grid.index(ni, nj);
        if (parent[n] == kDry) continue;
        std::size_t a = root(c), b = root(n);
        if (a == b) continue;
        if (sign * psi.values[peak[a]] < sign * psi.values[peak[b]]) std::swap(a, b);
        keep(peak[b], sign * (psi.values[peak[b]] - psi.values[c]), size[b]);  // b ends here
        parent[b] = a;
        size[a] += size[b];
      }
    }
    for (std::size_t c : order)
      if (root(c) == c) keep(peak[c], sign * psi.values[peak[c]], size[c]);
  }
  std::sort(gyres.begin(), gyres.end(), [](const Gyre& a, const Gyre& b) {
    return std::abs(a.extremum) > std::abs(b.extremum);
  });
  return gyres;
}

}  // namespace seiche::test_support
