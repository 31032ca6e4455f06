// Acceptance of xml_cases/lake_balaton.xml (issue 16): Lake Balaton on its GSHHG shoreline and a
// synthetic raster bed (data/lake_balaton_shore.geojson, data/lake_balaton_bed.tif), 25 h at the
// case's default dx = 100 m:
// - the lake's longitudinal seiche, measured in the independent C-grid solver of bench/reference
//   on the same two files (100 m cells): a weak wind pulse (2 m/s along the axis for 3 h) tilts
//   the surface, then the set-up between the two ends oscillates freely; its period (from the
//   zero crossings) is the case's `seiche_period`, over which the wind is ramped, within 2 %;
// - at rest (--set wind=0): max speed below 1e-3 m/s and the surface within 1 mm at every output
//   time, no particle confined, the kernel-sum calibration converged;
// - under the default wind (12 m/s from the south-west), against the grid reference on the same
//   files: the set-up between the two ends (the case's probe `ends`, 2 km inside each end along
//   the axis, averaged over the last seiche period), the max speed and the stream function's
//   extrema within 15 %, the same gyres (by prominence: the same number, each SPH gyre within
//   3 km of a grid gyre of its sense, extrema within 15 %), no particle confined. The linear estimate
//   tau L / (rho g h) is printed beside them.
// The wind run's folder gets psi.csv (x, y, psi per wet cell), and lake_balaton_grid beside it the
// grid's psi.csv and probes.csv (t, point, eta), for scripts/validation/plot_lake_balaton.py.
// Label long: each SPH run takes about 10 minutes on one core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>

#include "lake_grid_figures.hpp"
#include "lake_measures.hpp"
#include "seiche/gis/shoreline.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

const std::string kData = std::string(SEICHE_SOURCE_DIR) + "/xml_cases/data/";
const std::string kShoreline = kData + "lake_balaton_shore.geojson";
const std::string kRaster = kData + "lake_balaton_bed.tif";
constexpr double kParticleSpacing = 100.0;
constexpr double kGridSpacing = 100.0;
constexpr double kEndTime = 25 * 3600.0;
constexpr int kFrames = 50;  // every 30 min: about 20 frames in the last seiche period
// The case's probe `ends` (Keszthely bay, the bay of Balatonkenese).
const std::vector<std::pair<double, double>> kEnds = {{514045, 155871}, {580789, 185621}};

std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

/// A plain number parameter of the case file, `<parameter name="NAME" ...>VALUE</parameter>`.
double case_parameter(const std::string& name) {
  const std::string text = slurp(std::string(SEICHE_SOURCE_DIR) + "/xml_cases/lake_balaton.xml");
  const std::regex pattern("<parameter name=\"" + name + "\"[^>]*>([^<]+)</parameter>");
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return NAN;
  return std::stod(match[1].str());
}

/// The case's wind: `wind` m/s from `wind_from` degrees (clockwise from north).
std::pair<double, double> case_wind() {
  const double speed = case_parameter("wind");
  const double from = case_parameter("wind_from") * std::acos(-1.0) / 180;
  return {-speed * std::sin(from), -speed * std::cos(from)};
}

swe_test::LakeShape lake_shape() {
  const gis::Shoreline shore = gis::read_shoreline(kShoreline, gis::FeatureChoice{}, "");
  return swe_test::polygon_lake({shore.outer.begin(), shore.outer.end()}, {});
}

reference::LakeSetup grid_setup() {
  reference::LakeSetup setup;
  setup.bed = reference::LakeBed::Files;
  setup.raster_file = kRaster;
  setup.shoreline_file = kShoreline;
  setup.spacing = kGridSpacing;
  setup.end_time = kEndTime;
  setup.probe_points = kEnds;
  return setup;
}

/// The mean of `values` over the samples with time >= from.
double mean_from(const std::vector<double>& times, const std::vector<double>& values, double from) {
  double sum = 0;
  int count = 0;
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] >= from) {
      sum += values[k];
      ++count;
    }
  return count > 0 ? sum / count : NAN;
}

/// The times where `values` changes sign after `from` (linear between samples).
std::vector<double> zero_crossings(const std::vector<double>& times,
                                   const std::vector<double>& values, double from) {
  std::vector<double> crossings;
  for (std::size_t k = 0; k + 1 < times.size(); ++k)
    if (times[k] >= from && values[k] * values[k + 1] < 0)
      crossings.push_back(times[k] +
                          (times[k + 1] - times[k]) * values[k] / (values[k] - values[k + 1]));
  return crossings;
}

void print(const char* who, const swe_test::LakeFigures& f, double setup) {
  std::printf("  %-5s set-up %.4f m, max speed %.4f m/s, psi in [%.1f, %.1f] m^3/s, %zu gyre(s):",
              who, setup, f.max_speed, f.psi_min, f.psi_max, f.gyres.size());
  for (const auto& gyre : f.gyres)
    std::printf(" %s %.1f at (%.0f, %.0f)", gyre.sign > 0 ? "ccw" : "cw", gyre.extremum, gyre.x,
                gyre.y);
  std::printf("\n");
}

TEST(SweLakeBalaton, SeichePeriodOfTheGridReferenceIsTheCasesRamp) {
  const double period = case_parameter("seiche_period");
  ASSERT_TRUE(std::isfinite(period));
  reference::LakeSetup setup = grid_setup();
  // 2 m/s along the wind's direction for 3 h, then calm: small enough that the quadratic
  // friction barely damps the free oscillation.
  const auto [wx, wy] = case_wind();
  const double weak = 2.0 / std::hypot(wx, wy);
  const double release = 10860;
  setup.wind_series = {{{0, 10800, release, kEndTime}, {weak * wx, weak * wx, 0, 0}},
                       {{0, 10800, release, kEndTime}, {weak * wy, weak * wy, 0, 0}}};
  setup.ramp = 0;
  setup.probe_interval = 120;
  const reference::LakeFields fields = reference::run_lake(setup);
  std::vector<double> setup_between_ends;
  for (const auto& eta : fields.probes.eta) setup_between_ends.push_back(eta[1] - eta[0]);
  const std::vector<double> crossings =
      zero_crossings(fields.probes.times, setup_between_ends, release);
  ASSERT_GE(crossings.size(), 3u) << "the set-up does not oscillate after the wind stops";
  // Every other crossing is one period apart.
  double sum = 0;
  for (std::size_t k = 0; k + 2 < crossings.size(); ++k) sum += crossings[k + 2] - crossings[k];
  const double measured = sum / static_cast<double>(crossings.size() - 2);
  const double mean_depth = 3.2, length = 77e3;
  std::printf("lake_balaton seiche (grid, %g m cells): period %.0f s (%.2f h) from %zu zero "
              "crossings; the case's seiche_period %.0f s; Merian 2 L / sqrt(g h) for L = 77 km, "
              "h = 3.2 m: %.0f s (%.2f h)\n",
              kGridSpacing, measured, measured / 3600, crossings.size(), period,
              2 * length / std::sqrt(9.81 * mean_depth),
              2 * length / std::sqrt(9.81 * mean_depth) / 3600);
  EXPECT_NEAR(measured, period, 0.02 * period);
}

TEST(SweLakeBalaton, StaysAtRestOnTheShorelineAndRasterBedAtEveryOutputTimeOver25Hours) {
  const swe_test::RunResult& run =
      swe_test::run_case_once("lake_balaton", {{"wind", "0"}}, "lake_balaton_rest");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  // The case's 25 frames (hourly) after the initial one.
  const auto [worst_speed, worst_deviation] =
      swe_test::expect_at_rest_every_frame(run, 1e-3, 1e-3, 26);
  swe_test::expect_no_confinement(run);
  EXPECT_EQ(slurp(run.folder + "/run.log").find("group 'calibrate' hit its iteration cap"),
            std::string::npos);
  std::printf("lake_balaton at rest: max speed %.3e m/s, max |eta| %.3e m over 25 h\n",
              worst_speed, worst_deviation);
}

TEST(SweLakeBalaton, WindSetUpSpeedAndGyresMatchTheGridReference) {
  const double period = case_parameter("seiche_period");
  const swe_test::RunResult& run = swe_test::run_case_once(
      "lake_balaton", {{"frames", std::to_string(kFrames)}}, "lake_balaton");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  swe_test::expect_no_confinement(run);
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "lake_balaton");
  EXPECT_NEAR(frame.time, kEndTime, 1e-6);
  const double from = kEndTime - period;

  // SPH: the probe's eta at each end, averaged over the frames of the last seiche period.
  const swe_test::Table probe = swe_test::read_table(run.folder + "/probe_ends.csv");
  std::vector<double> times[2], eta[2];
  const auto t = probe.column("t"), point = probe.column("point"), surface = probe.column("eta");
  for (std::size_t k = 0; k < t.size(); ++k) {
    const int p = static_cast<int>(point[k]);
    ASSERT_TRUE(p == 0 || p == 1);
    times[p].push_back(t[k]);
    eta[p].push_back(surface[k]);
  }
  const double sph_setup = mean_from(times[1], eta[1], from) - mean_from(times[0], eta[0], from);

  reference::LakeSetup setup = grid_setup();
  std::tie(setup.wind_x, setup.wind_y) = case_wind();
  setup.ramp = period;
  setup.probe_interval = kEndTime / kFrames;
  const reference::LakeFields fields = reference::run_lake(setup);
  std::vector<double> grid_sw, grid_ne;
  for (const auto& values : fields.probes.eta) {
    grid_sw.push_back(values[0]);
    grid_ne.push_back(values[1]);
  }
  const double grid_setup_ends =
      mean_from(fields.probes.times, grid_ne, from) - mean_from(fields.probes.times, grid_sw, from);

  const swe_test::LakeFigures sph = swe_test::measure_lake(
      frame, lake_shape(), 2 * kParticleSpacing, kGridSpacing, 2 * kParticleSpacing);
  swe_test::write_psi(sph.psi, run.folder + "/psi.csv");
  const swe_test::LakeFigures grid = swe_test::grid_figures(fields);
  const std::string grid_folder =
      std::filesystem::path(run.folder).parent_path().string() + "/lake_balaton_grid";
  std::filesystem::create_directories(grid_folder);
  swe_test::write_psi(grid.psi, grid_folder + "/psi.csv");
  EXPECT_TRUE(reference::write_lake_probes(grid_folder + "/probes.csv", fields.probes));

  // Linear set-up (wind stress over the water's weight): tau / rho = k_v |w| w, its component
  // along the axis between the probes, over g h with h = 3.2 m the mean depth.
  const auto [wx, wy] = case_wind();
  const double speed = std::hypot(wx, wy);
  const double along_x = kEnds[1].first - kEnds[0].first, along_y = kEnds[1].second - kEnds[0].second;
  const double distance = std::hypot(along_x, along_y);
  const double stress = reference::wind_coefficient(speed) * speed *
                        (wx * along_x + wy * along_y) / distance;
  const double linear = stress * distance / (9.81 * 3.2);
  std::printf("lake_balaton, set-up between the ends averaged over t >= %.0f s; linear estimate "
              "tau L / (rho g h) = %.4f m (L = %.0f m between the probes, h = 3.2 m):\n",
              from, linear, distance);
  print("SPH", sph, sph_setup);
  print("grid", grid, grid_setup_ends);
  swe_test::expect_within(sph_setup, grid_setup_ends, 0.15, "set-up between the ends");
  // Gyres by prominence (test_support::find_prominent_gyres): along this chain of basins the
  // saddles between neighbouring gyres lie near 20 % of max |psi|, where the region rule of the
  // other lakes (sph.gyres) merges or splits them with the last digit of psi.
  const auto sph_gyres = test_support::find_prominent_gyres(sph.psi, 0.2);
  const auto grid_gyres = test_support::find_prominent_gyres(grid.psi, 0.2);
  std::printf("  gyres by prominence >= 0.2 max |psi| (SPH | grid):\n");
  for (std::size_t k = 0; k < std::max(sph_gyres.size(), grid_gyres.size()); ++k) {
    const auto show = [&](const std::vector<test_support::Gyre>& gyres) {
      if (k < gyres.size())
        std::printf(" %s %7.1f at (%.0f, %.0f)", gyres[k].sign > 0 ? "ccw" : " cw",
                    gyres[k].extremum, gyres[k].x, gyres[k].y);
      else
        std::printf("%36s", "");
    };
    std::printf("   ");
    show(sph_gyres);
    std::printf("  |");
    show(grid_gyres);
    std::printf("\n");
  }
  EXPECT_EQ(sph_gyres.size(), grid_gyres.size());
  // Each SPH gyre has a grid gyre of its sense within 3 km (half the width of the basins the
  // broad middle gyres fill; their extrema lie on plateaus of psi), its extremum within 15 %.
  for (const auto& gyre : sph_gyres) {
    const test_support::Gyre* nearest = nullptr;
    for (const auto& other : grid_gyres)
      if (other.sign == gyre.sign &&
          (!nearest || std::hypot(other.x - gyre.x, other.y - gyre.y) <
                           std::hypot(nearest->x - gyre.x, nearest->y - gyre.y)))
        nearest = &other;
    ASSERT_NE(nearest, nullptr) << "no grid gyre of the sense of the SPH gyre at (" << gyre.x
                                << ", " << gyre.y << ")";
    EXPECT_LE(std::hypot(nearest->x - gyre.x, nearest->y - gyre.y), 3000.0)
        << "SPH gyre at (" << gyre.x << ", " << gyre.y << ")";
    swe_test::expect_within(gyre.extremum, nearest->extremum, 0.15, "a gyre's extremum");
  }
  swe_test::expect_within(sph.max_speed, grid.max_speed, 0.15, "max speed");
  swe_test::expect_within(sph.psi_max, grid.psi_max, 0.15, "psi max");
  swe_test::expect_within(sph.psi_min, grid.psi_min, 0.15, "psi min");
}

}  // namespace
