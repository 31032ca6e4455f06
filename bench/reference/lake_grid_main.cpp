// lake_grid: the independent C-grid reference for the shipped lakes (docs/reference-solvers.md).
//   lake_grid --bed flat|slope|double|ellipse [--wx -10 --wy 10 --depth 2 --ramp 10800
//             --t-end 90000 --dx 25 --manning 0.02 --cfl 0.9 --advection 1] --out DIR
//   lake_grid --bed files --raster BED.tif --shoreline SHORE.geojson [the options above]
//   the wind from a series file (seiche/series/time_series.hpp) instead of --wx, --wy:
//     --wind-file WIND.csv [--wind-time time] [--wind-start ISO8601]
//     (--wind-u U --wind-v V | --wind-speed SPEED --wind-direction DIRECTION)
//   --snapshots T1,T2,...: also DIR/snapshots.csv (t, max_speed, psi_min, psi_max at each)
//   --probes "X1,Y1;X2,Y2" [--probe-every S]: also DIR/probes.csv (t, point, eta: the surface of
//     the wet cell holding each point, at t = 0 and after the first step past every S seconds;
//     S = 0, the default: every step)
// writes DIR/fields.csv (x,y,z,b,eta,vx,vy,psi per wet cell) and DIR/summary.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "reference/lake_grid.hpp"
#include "reference/lake_summary.hpp"
#include "seiche/series/iso_time.hpp"
#include "seiche/series/series_error.hpp"

namespace {

std::vector<double> numbers_of(const std::string& list) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    values.push_back(std::stod(list.substr(begin, comma - begin)));
    begin = comma + 1;
  }
  return values;
}

/// DIR/snapshots.csv: the figures of each snapshot; false when it cannot be written.
bool write_snapshots(const std::string& out_dir, const seiche::reference::LakeSetup& setup,
                     const std::vector<seiche::reference::LakeFields>& snapshots) {
  FILE* file = std::fopen((out_dir + "/snapshots.csv").c_str(), "w");
  if (!file) return false;
  std::fprintf(file, "t,max_speed,psi_min,psi_max\n");
  for (const auto& fields : snapshots) {
    const auto summary = seiche::reference::summarise_lake(setup, fields);
    std::fprintf(file, "%.10g,%.8g,%.8g,%.8g\n", fields.time, summary.max_speed, summary.psi_min,
                 summary.psi_max);
  }
  return std::fclose(file) == 0;
}

/// "X1,Y1;X2,Y2" as points; throws std::invalid_argument when a point is not two numbers.
std::vector<std::pair<double, double>> points_of(const std::string& list) {
  std::vector<std::pair<double, double>> points;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(';', begin), list.size());
    const std::vector<double> xy = numbers_of(list.substr(begin, end - begin));
    if (xy.size() != 2) throw std::invalid_argument("a probe point needs x,y");
    points.emplace_back(xy[0], xy[1]);
    begin = end + 1;
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seiche::reference;
  LakeSetup setup;
  std::string out_dir;
  seiche::series::WindSeriesSpec wind;
  if (argc % 2 == 0) {
    std::fprintf(stderr,
                 "lake_grid: every option takes a value (see the header of lake_grid_main.cpp)\n");
    return 2;
  }
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string name = argv[k], value = argv[k + 1];
    try {
      if (name == "--bed") {
        if (!parse_lake_bed(value, setup.bed)) {
          std::fprintf(stderr,
                       "lake_grid: unknown bed '%s' (flat, slope, double, ellipse or files)\n",
                       value.c_str());
          return 2;
        }
      } else if (name == "--wx")
        setup.wind_x = std::stod(value);
      else if (name == "--wy")
        setup.wind_y = std::stod(value);
      else if (name == "--depth")
        setup.depth = std::stod(value);
      else if (name == "--ramp")
        setup.ramp = std::stod(value);
      else if (name == "--t-end")
        setup.end_time = std::stod(value);
      else if (name == "--dx")
        setup.spacing = std::stod(value);
      else if (name == "--manning")
        setup.manning = std::stod(value);
      else if (name == "--cfl")
        setup.cfl = std::stod(value);
      else if (name == "--advection")
        setup.advection = std::stoi(value) != 0;
      else if (name == "--raster")
        setup.raster_file = value;
      else if (name == "--shoreline")
        setup.shoreline_file = value;
      else if (name == "--out")
        out_dir = value;
      else if (name == "--wind-file")
        wind.file = value;
      else if (name == "--wind-time")
        wind.axis.column = value;
      else if (name == "--wind-start") {
        wind.axis.start = seiche::series::parse_iso8601(value);
        if (!wind.axis.start) {
          std::fprintf(stderr, "lake_grid: --wind-start '%s' is not an ISO 8601 date (%s)\n",
                       value.c_str(), seiche::series::kIso8601Forms);
          return 2;
        }
      } else if (name == "--wind-u")
        wind.u_column = value;
      else if (name == "--wind-v")
        wind.v_column = value;
      else if (name == "--wind-speed")
        wind.speed_column = value;
      else if (name == "--wind-direction")
        wind.direction_column = value;
      else if (name == "--snapshots")
        setup.snapshot_times = numbers_of(value);
      else if (name == "--probes")
        setup.probe_points = points_of(value);
      else if (name == "--probe-every")
        setup.probe_interval = std::stod(value);
      else {
        std::fprintf(stderr, "lake_grid: unknown option %s\n", name.c_str());
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "lake_grid: %s needs a number, got '%s'\n", name.c_str(), value.c_str());
      return 2;
    }
  }
  if (setup.bed == LakeBed::Files && (setup.raster_file.empty() || setup.shoreline_file.empty())) {
    std::fprintf(stderr, "lake_grid: --bed files needs --raster FILE and --shoreline FILE\n");
    return 2;
  }
  const bool by_components = !wind.u_column.empty() && !wind.v_column.empty();
  const bool by_direction = !wind.speed_column.empty() && !wind.direction_column.empty();
  if (!wind.file.empty() && by_components == by_direction) {
    std::fprintf(stderr, "lake_grid: --wind-file needs --wind-u and --wind-v, or --wind-speed and "
                         "--wind-direction\n");
    return 2;
  }
  std::vector<LakeFields> snapshots;
  try {
    if (!wind.file.empty()) setup.wind_series = seiche::series::read_wind_series(wind);
    snapshots = run_lake_snapshots(setup);
  } catch (const std::runtime_error& error) {  // SeriesError too
    std::fprintf(stderr, "lake_grid: %s\n", error.what());
    return 2;
  }
  const LakeFields& fields = snapshots.back();
  const LakeSummary summary = summarise_lake(setup, fields);
  std::printf("t = %.0f s, %ld steps, %d x %d cells of %.4g m\n", fields.time, fields.steps,
              fields.grid.nx, fields.grid.ny, fields.grid.spacing);
  std::printf("max speed %.4g m/s, psi in [%.4g, %.4g] m^3/s, gyres %zu (", summary.max_speed,
              summary.psi_min, summary.psi_max, summary.gyres.size());
  for (const auto& gyre : summary.gyres)
    std::printf(" %s at (%.0f, %.0f)", gyre.sign > 0 ? "ccw" : "cw", gyre.x, gyre.y);
  std::printf(
      " )\nsurface slope (%.4g, %.4g), |slope| %.4g, eta range %.4g m, chord setup %.4g m\n",
      summary.slope_x, summary.slope_y, std::hypot(summary.slope_x, summary.slope_y),
      summary.eta_range, summary.chord_setup);
  for (const auto& island : summary.islands)
    std::printf("island at (%.0f, %.0f): psi %.4g m^3/s (%d cuts, spread %.3g)\n", island.x,
                island.y, island.psi, island.cuts, island.spread);
  std::printf("volume change %.3g m^3 of %.6g m^3\n", fields.final_volume - fields.initial_volume,
              fields.initial_volume);
  if (out_dir.empty()) return 0;
  std::filesystem::create_directories(out_dir);
  if (!setup.snapshot_times.empty() && !write_snapshots(out_dir, setup, snapshots)) {
    std::fprintf(stderr, "lake_grid: cannot write %s/snapshots.csv\n", out_dir.c_str());
    return 1;
  }
  if (!setup.probe_points.empty() && !write_lake_probes(out_dir + "/probes.csv", fields.probes)) {
    std::fprintf(stderr, "lake_grid: cannot write %s/probes.csv\n", out_dir.c_str());
    return 1;
  }
  FILE* file = std::fopen((out_dir + "/fields.csv").c_str(), "w");
  if (!file) {
    std::fprintf(stderr, "lake_grid: cannot write %s/fields.csv\n", out_dir.c_str());
    return 1;
  }
  std::fprintf(file, "x,y,z,b,eta,vx,vy,psi\n");
  const auto& grid = fields.grid;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t c = grid.index(i, j);
      if (!fields.wet[c]) continue;
      std::fprintf(file, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", grid.centre_x(i),
                   grid.centre_y(j), fields.z[c], fields.b[c], fields.eta[c], fields.vx[c],
                   fields.vy[c], summary.psi[c]);
    }
  std::fclose(file);
  file = std::fopen((out_dir + "/summary.csv").c_str(), "w");
  if (!file) return 1;
  std::fprintf(file,
               "t,dx,max_speed,psi_min,psi_max,gyres,gyres_ccw,gyres_cw,slope_x,slope_y,"
               "slope,eta_range,chord_setup,volume_change,islands,island_psi\n");
  int ccw = 0;
  for (const auto& gyre : summary.gyres) ccw += gyre.sign > 0;
  // island_psi: the first island's (lake_grid prints every island's).
  std::fprintf(file, "%.10g,%.6g,%.8g,%.8g,%.8g,%zu,%d,%zu,%.8g,%.8g,%.8g,%.8g,%.8g,%.4g,%zu,%.8g\n",
               fields.time, grid.spacing, summary.max_speed, summary.psi_min, summary.psi_max,
               summary.gyres.size(), ccw, summary.gyres.size() - ccw, summary.slope_x,
               summary.slope_y, std::hypot(summary.slope_x, summary.slope_y), summary.eta_range,
               summary.chord_setup, fields.final_volume - fields.initial_volume,
               summary.islands.size(), summary.islands.empty() ? 0.0 : summary.islands[0].psi);
  std::fclose(file);
  return 0;
}
