#include "reference/lake_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "reference/lake_files.hpp"

namespace seiche::reference {
namespace {

constexpr double kSquareSide = 2000.0;
constexpr double kEllipseSemiAxisX = 700.0;
constexpr double kEllipseSemiAxisY = 1250.0;

bool inside_lake(const LakeSetup& setup, double x, double y) {
  if (setup.bed != LakeBed::Ellipse) return x > 0 && x < kSquareSide && y > 0 && y < kSquareSide;
  const double ex = x / kEllipseSemiAxisX, ey = y / kEllipseSemiAxisY;
  return ex * ex + ey * ey < 1.0;
}

test_support::RegularGrid lake_grid_for(const LakeSetup& setup) {
  if (setup.bed == LakeBed::Ellipse) {
    const int nx = static_cast<int>(std::ceil(2 * kEllipseSemiAxisX / setup.spacing));
    const int ny = static_cast<int>(std::ceil(2 * kEllipseSemiAxisY / setup.spacing));
    return {-0.5 * nx * setup.spacing, -0.5 * ny * setup.spacing, setup.spacing, nx, ny};
  }
  const int n = static_cast<int>(std::lround(kSquareSide / setup.spacing));
  return {0.0, 0.0, kSquareSide / n, n, n};
}

/// The wet mask and bed of the lake: from the files, or the analytic lake's cell centres.
LakeMap lake_map(const LakeSetup& setup) {
  if (setup.bed == LakeBed::Files)
    return lake_map_from_files(setup.raster_file, setup.shoreline_file, setup.spacing);
  LakeMap map;
  map.grid = lake_grid_for(setup);
  map.wet.assign(map.grid.size(), 0);
  map.z.assign(map.grid.size(), 0.0);
  for (int j = 0; j < map.grid.ny; ++j)
    for (int i = 0; i < map.grid.nx; ++i) {
      const double x = map.grid.centre_x(i), y = map.grid.centre_y(j);
      const std::size_t c = map.grid.index(i, j);
      map.wet[c] = inside_lake(setup, x, y) ? 1 : 0;
      map.z[c] = map.wet[c] ? lake_bed_elevation(setup, x, y) : 0.0;
    }
  return map;
}

/// Upwind difference of `field` along one axis at a face: the backward difference where the
/// carrying velocity is positive, the forward one where it is negative (zero across a wall).
double upwind_derivative(double carrier, double backward, double forward) {
  return carrier > 0.0 ? backward : forward;
}

}  // namespace

bool parse_lake_bed(const std::string& name, LakeBed& bed) {
  if (name == "flat")
    bed = LakeBed::Flat;
  else if (name == "slope")
    bed = LakeBed::Slope;
  else if (name == "double")
    bed = LakeBed::Double;
  else if (name == "ellipse")
    bed = LakeBed::Ellipse;
  else if (name == "files")
    bed = LakeBed::Files;
  else
    return false;
  return true;
}

double wind_coefficient(double wind_speed) {
  if (wind_speed < 5.6) return 1.2e-6;
  const double excess = 1.0 - 5.6 / wind_speed;
  return 1.2e-6 + 2.25e-6 * excess * excess;
}

double lake_bed_elevation(const LakeSetup& setup, double x, double y) {
  switch (setup.bed) {
    case LakeBed::Flat:
      return -setup.depth;
    case LakeBed::Slope:
      return -0.5 - 1.5 * x / kSquareSide;
    case LakeBed::Double:
      return -2.0 + 1.5 * std::abs(x - 1000.0) / 1000.0;
    case LakeBed::Ellipse:
      return 2e-6 * (x * x + 0.25 * y * y) - 2.0;
    case LakeBed::Files:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::pair<double, double> wind_stress_at(const LakeSetup& setup, double t) {
  double wx = setup.wind_x, wy = setup.wind_y;
  if (setup.wind_series) {
    wx = setup.wind_series->first.at(t);
    wy = setup.wind_series->second.at(t);
    if (std::isnan(wx) || std::isnan(wy))
      throw std::runtime_error("the wind series does not cover t = " + std::to_string(t) + " s");
  }
  const double speed = std::hypot(wx, wy);
  return {wind_coefficient(speed) * speed * wx, wind_coefficient(speed) * speed * wy};
}

bool write_lake_probes(const std::string& path, const LakeProbes& probes) {
  FILE* file = std::fopen(path.c_str(), "w");
  if (!file) return false;
  std::fprintf(file, "t,point,eta\n");
  for (std::size_t k = 0; k < probes.times.size(); ++k)
    for (std::size_t p = 0; p < probes.eta[k].size(); ++p)
      std::fprintf(file, "%.10g,%zu,%.10g\n", probes.times[k], p, probes.eta[k][p]);
  return std::fclose(file) == 0;
}

LakeFields run_lake(const LakeSetup& setup) { return run_lake_snapshots(setup).back(); }

std::vector<LakeFields> run_lake_snapshots(const LakeSetup& setup) {
  std::vector<LakeFields> snapshots;
  LakeFields out;
  LakeMap map = lake_map(setup);
  out.grid = map.grid;
  out.wet = std::move(map.wet);
  out.z = std::move(map.z);
  const auto& grid = out.grid;
  const int nx = grid.nx, ny = grid.ny;
  const double dx = grid.spacing, g = setup.gravity, n2 = setup.manning * setup.manning;
  const std::size_t cells = grid.size();
  out.eta.assign(cells, 0.0);
  auto wet = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < ny && out.wet[grid.index(i, j)];
  };
  // Faces: u(i, j) on the west face of cell (i, j), i in [0, nx]; v(i, j) on its south face.
  auto u_index = [&](int i, int j) { return static_cast<std::size_t>(i + (nx + 1) * j); };
  auto v_index = [&](int i, int j) { return static_cast<std::size_t>(i + nx * j); };
  std::vector<double> u((nx + 1) * ny, 0.0), v(nx * (ny + 1), 0.0);
  std::vector<double> u_next = u, v_next = v;
  std::vector<std::uint8_t> u_open(u.size(), 0), v_open(v.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) u_open[u_index(i, j)] = wet(i - 1, j) && wet(i, j);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) v_open[v_index(i, j)] = wet(i, j - 1) && wet(i, j);
  auto depth = [&](int i, int j) {
    const std::size_t c = grid.index(i, j);
    return out.eta[c] - out.z[c];
  };
  auto volume = [&] {
    double sum = 0.0;
    for (std::size_t c = 0; c < cells; ++c)
      if (out.wet[c]) sum += (out.eta[c] - out.z[c]) * dx * dx;
    return sum;
  };
  out.initial_volume = volume();
  // u at v points and v at u points: the mean of the four surrounding faces (C-grid).
  auto v_at_u = [&](int i, int j) {
    return 0.25 * (v[v_index(i - 1, j)] + v[v_index(i, j)] + v[v_index(i - 1, j + 1)] +
                   v[v_index(i, j + 1)]);
  };
  auto u_at_v = [&](int i, int j) {
    return 0.25 * (u[u_index(i, j - 1)] + u[u_index(i + 1, j - 1)] + u[u_index(i, j)] +
                   u[u_index(i + 1, j)]);
  };
  // The cell-centred fields of the current state; velocities are the means of each cell's faces.
  auto snapshot = [&](double time) {
    LakeFields fields = out;
    fields.time = time;
    fields.final_volume = volume();
    fields.b.assign(cells, 0.0);
    fields.vx.assign(cells, 0.0);
    fields.vy.assign(cells, 0.0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = grid.index(i, j);
        if (!out.wet[c]) continue;
        fields.b[c] = depth(i, j);
        fields.vx[c] = 0.5 * (u[u_index(i, j)] + u[u_index(i + 1, j)]);
        fields.vy[c] = 0.5 * (v[v_index(i, j)] + v[v_index(i, j + 1)]);
      }
    return fields;
  };
  // The probes' cells; a probe outside the water is an error.
  std::vector<std::size_t> probe_cells;
  for (const auto& [x, y] : setup.probe_points) {
    const int i = static_cast<int>(std::floor((x - grid.origin_x) / dx));
    const int j = static_cast<int>(std::floor((y - grid.origin_y) / dx));
    if (!wet(i, j))
      throw std::runtime_error("probe point (" + std::to_string(x) + ", " + std::to_string(y) +
                               ") is not in a wet cell");
    probe_cells.push_back(grid.index(i, j));
  }
  double next_probe = 0.0;
  auto record_probes = [&](double time) {
    if (probe_cells.empty() || time < next_probe) return;
    out.probes.times.push_back(time);
    out.probes.eta.emplace_back();
    for (std::size_t c : probe_cells) out.probes.eta.back().push_back(out.eta[c]);
    if (setup.probe_interval > 0)
      while (next_probe <= time) next_probe += setup.probe_interval;
  };
  record_probes(0.0);
  std::size_t next_snapshot = 0;
  double time = 0.0;
  while (time < setup.end_time) {
    double fastest = 0.0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (wet(i, j)) fastest = std::max(fastest, std::sqrt(g * std::max(depth(i, j), 0.0)));
    double largest_velocity = 0.0;
    for (double value : u) largest_velocity = std::max(largest_velocity, std::abs(value));
    for (double value : v) largest_velocity = std::max(largest_velocity, std::abs(value));
    double dt = setup.cfl * dx / (std::sqrt(2.0) * (fastest + largest_velocity));
    const double stop = next_snapshot < setup.snapshot_times.size()
                            ? std::min(setup.snapshot_times[next_snapshot], setup.end_time)
                            : setup.end_time;
    const bool lands = time + dt >= stop;
    if (lands) dt = stop - time;
    const double ramp = setup.ramp > 0.0 ? std::min((time + dt) / setup.ramp, 1.0) : 1.0;
    const auto [stress_x, stress_y] = wind_stress_at(setup, time + dt);
    // Momentum on the open faces, from the old velocities and surface.
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i < nx; ++i) {
        const std::size_t f = u_index(i, j);
        if (!u_open[f]) continue;
        const double b_face = 0.5 * (depth(i - 1, j) + depth(i, j));
        const double cross = v_at_u(i, j);
        double force = -g * (out.eta[grid.index(i, j)] - out.eta[grid.index(i - 1, j)]) / dx +
                       ramp * stress_x / b_face;
        if (setup.advection) {
          const double back_x =
              u_open[u_index(i - 1, j)] ? (u[f] - u[u_index(i - 1, j)]) / dx : 0.0;
          const double fore_x =
              u_open[u_index(i + 1, j)] ? (u[u_index(i + 1, j)] - u[f]) / dx : 0.0;
          const double back_y =
              j > 0 && u_open[u_index(i, j - 1)] ? (u[f] - u[u_index(i, j - 1)]) / dx : 0.0;
          const double fore_y =
              j + 1 < ny && u_open[u_index(i, j + 1)] ? (u[u_index(i, j + 1)] - u[f]) / dx : 0.0;
          force -= u[f] * upwind_derivative(u[f], back_x, fore_x) +
                   cross * upwind_derivative(cross, back_y, fore_y);
        }
        const double speed = std::hypot(u[f], cross);
        u_next[f] = (u[f] + dt * force) / (1.0 + dt * g * n2 * speed / std::pow(b_face, 4.0 / 3.0));
      }
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = v_index(i, j);
        if (!v_open[f]) continue;
        const double b_face = 0.5 * (depth(i, j - 1) + depth(i, j));
        const double cross = u_at_v(i, j);
        double force = -g * (out.eta[grid.index(i, j)] - out.eta[grid.index(i, j - 1)]) / dx +
                       ramp * stress_y / b_face;
        if (setup.advection) {
          const double back_y =
              v_open[v_index(i, j - 1)] ? (v[f] - v[v_index(i, j - 1)]) / dx : 0.0;
          const double fore_y =
              v_open[v_index(i, j + 1)] ? (v[v_index(i, j + 1)] - v[f]) / dx : 0.0;
          const double back_x =
              i > 0 && v_open[v_index(i - 1, j)] ? (v[f] - v[v_index(i - 1, j)]) / dx : 0.0;
          const double fore_x =
              i + 1 < nx && v_open[v_index(i + 1, j)] ? (v[v_index(i + 1, j)] - v[f]) / dx : 0.0;
          force -= cross * upwind_derivative(cross, back_x, fore_x) +
                   v[f] * upwind_derivative(v[f], back_y, fore_y);
        }
        const double speed = std::hypot(cross, v[f]);
        v_next[f] = (v[f] + dt * force) / (1.0 + dt * g * n2 * speed / std::pow(b_face, 4.0 / 3.0));
      }
    // Continuity in flux form with the new velocities and the old face depths.
    std::vector<double> eta_next = out.eta;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!wet(i, j)) continue;
        auto flux_x = [&](int face_i) {
          const std::size_t f = u_index(face_i, j);
          return u_open[f] ? 0.5 * (depth(face_i - 1, j) + depth(face_i, j)) * u_next[f] : 0.0;
        };
        auto flux_y = [&](int face_j) {
          const std::size_t f = v_index(i, face_j);
          return v_open[f] ? 0.5 * (depth(i, face_j - 1) + depth(i, face_j)) * v_next[f] : 0.0;
        };
        eta_next[grid.index(i, j)] -=
            dt / dx * (flux_x(i + 1) - flux_x(i) + flux_y(j + 1) - flux_y(j));
      }
    out.eta.swap(eta_next);
    u.swap(u_next);
    v.swap(v_next);
    time = lands ? stop : time + dt;
    ++out.steps;
    record_probes(time);
    if (lands && next_snapshot < setup.snapshot_times.size() && stop < setup.end_time) {
      snapshots.push_back(snapshot(time));
      ++next_snapshot;
    }
  }
  snapshots.push_back(snapshot(time));
  return snapshots;
}

}  // namespace seiche::reference
