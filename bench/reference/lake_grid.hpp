#pragma once
/// \brief An independent grid solver of the depth-averaged lake model of docs/numerics.md ("The
/// model"), for validating the SPH lakes: a staggered Arakawa C-grid (eta at cell centres,
/// velocity components on the faces), forward-backward explicit steps (velocity first, then the
/// surface from the new fluxes, as the seed's symplectic Euler), closed walls on the faces between
/// wet and dry cells. Momentum (docs/numerics.md, seed eqs 9-16):
///     dv/dt = -g grad(eta) - g n^2 |v| v / b^(4/3) + r(t) k_v |w| w / b   [+ optional advection]
/// with the friction semi-implicit, v_new = (v + dt F) / (1 + dt g n^2 |v| / b^(4/3)), the wind
/// ramped linearly r(t) = min(t / ramp, 1) like the SPH cases, and the continuity equation in flux
/// form, d(eta)/dt + div(b v) = 0, so the volume is conserved to rounding. Not part of the product.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seiche/series/time_series.hpp"
#include "support/stream_function.hpp"

namespace seiche::reference {

/// The shipped analytic lakes, or Files: a shoreline and a bed raster (reference/lake_files.hpp).
enum class LakeBed { Flat, Slope, Double, Ellipse, Files };

/// \brief Parses "flat", "slope", "double", "ellipse" or "files"; false for any other name.
bool parse_lake_bed(const std::string& name, LakeBed& bed);

struct LakeSetup {
  LakeBed bed = LakeBed::Flat;
  double depth = 2.0;     ///< flat bed: z = -depth
  double wind_x = -10.0;  ///< wind 10 m above the surface, m/s (x east, y north)
  double wind_y = 10.0;
  double ramp = 10800.0;  ///< seconds over which the wind stress rises linearly to its value
  /// When given, the wind (east, north components, m/s) as a function of time, read from a series
  /// file (seiche/series/time_series.hpp), in place of wind_x, wind_y; the ramp still applies
  /// (0: none).
  std::optional<std::pair<series::TimeSeries, series::TimeSeries>> wind_series;
  double end_time = 90000.0;
  double spacing = 25.0;  ///< cell size dx = dy
  double manning = 0.02;
  double gravity = 9.81;
  double cfl = 0.9;       ///< dt = cfl dx / (sqrt(2) max(c + |v|)): below the C-grid limit
  bool advection = true;  ///< include v . grad(v) (first-order upwind)
  std::string raster_file;     ///< LakeBed::Files: the bed elevation z (band 1), positive up
  std::string shoreline_file;  ///< LakeBed::Files: one polygon, its interior rings the islands
  /// Times (s, increasing, up to end_time) at which run_lake_snapshots returns the fields; the
  /// steps are shortened to land on them.
  std::vector<double> snapshot_times;
  /// Points (x, y) whose surface eta (of the wet cell holding each) is recorded at t = 0 and
  /// then after the first step at or past each multiple of probe_interval (0: every step).
  std::vector<std::pair<double, double>> probe_points;
  double probe_interval = 0.0;
};

/// \brief The surface at the probe points: times[k] and eta[k][p] for point p.
struct LakeProbes {
  std::vector<double> times;
  std::vector<std::vector<double>> eta;
};

/// \brief Writes `probes` as CSV (t, point, eta: one row per point per time); false when the
/// file cannot be written.
bool write_lake_probes(const std::string& path, const LakeProbes& probes);

/// \brief Wind coefficient k_v of docs/numerics.md (Dean & Dalrymple): 1.2e-6 below 5.6 m/s, else
/// 1.2e-6 + 2.25e-6 (1 - 5.6/|w|)^2.
double wind_coefficient(double wind_speed);

/// \brief The bed elevation z(x, y) of the shipped analytic lakes (product.md); NaN for Files.
double lake_bed_elevation(const LakeSetup& setup, double x, double y);

/// \brief Cell-centred final fields; velocities are the means of the two faces of each cell.
struct LakeFields {
  test_support::RegularGrid grid;
  std::vector<std::uint8_t> wet;
  std::vector<double> z, b, eta, vx, vy;
  double time = 0.0;
  long steps = 0;
  double initial_volume = 0.0;
  double final_volume = 0.0;
  LakeProbes probes;  ///< up to this snapshot's time (setup.probe_points)
};

/// \brief Still water (eta = 0) at t = 0, run to setup.end_time. For LakeBed::Files the lake is
/// read from the files (lake_map_from_files; throws std::runtime_error naming a bad file).
LakeFields run_lake(const LakeSetup& setup);
/// \brief The same run, returning the fields at each of setup.snapshot_times before end_time (in
/// order), then at end_time.
std::vector<LakeFields> run_lake_snapshots(const LakeSetup& setup);

/// \brief The wind stress over the water density at time t (before the ramp), m^2/s^2:
/// k_v(|w|) |w| w of the constant wind or of the series.
std::pair<double, double> wind_stress_at(const LakeSetup& setup, double t);

}  // namespace seiche::reference
