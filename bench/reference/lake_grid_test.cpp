// The grid reference on a coarse grid (100 m cells, the full 25 h): the flat lake against its exact
// steady state, the gyre structure docs/numerics.md predicts for the sloped beds, conservation and
// the lake at rest; the wind from a series and the snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "reference/lake_grid.hpp"
#include "reference/lake_summary.hpp"

namespace seiche::reference {
namespace {

LakeSetup coarse(LakeBed bed) {
  LakeSetup setup;
  setup.bed = bed;
  setup.spacing = 100.0;
  return setup;
}

TEST(LakeGridWind, CoefficientMatchesTheNumericsCheckValues) {
  // docs/numerics.md evaluates them at |w| = 14.142 m/s (|(-10, 10)| rounded; the unrounded speed
  // gives k_v |w|^2 = 4.04178e-4).
  const double speed = 14.142;
  EXPECT_NEAR(wind_coefficient(speed), 2.0209e-6, 0.00005e-6);
  EXPECT_NEAR(wind_coefficient(speed) * speed * speed, 4.0417e-4, 0.00005e-4);
  EXPECT_DOUBLE_EQ(wind_coefficient(5.0), 1.2e-6);
}

TEST(LakeGridFlatBed, ComesToRestOnTheExactSteadySurface) {
  const LakeSetup setup = coarse(LakeBed::Flat);
  const LakeFields fields = run_lake(setup);
  // Steady state v = 0: g grad(eta) = tau / b with b = b0 + eta, so
  // (b0 + eta)^2 = b0^2 + 2 tau . x / g + C, C fixed by the conserved volume (mean eta = 0).
  const double speed = std::hypot(setup.wind_x, setup.wind_y);
  const double tau_x = wind_coefficient(speed) * speed * setup.wind_x;
  const double tau_y = wind_coefficient(speed) * speed * setup.wind_y;
  const auto& grid = fields.grid;
  auto exact = [&](std::size_t c, double constant) {
    const double x = grid.centre_x(static_cast<int>(c % grid.nx));
    const double y = grid.centre_y(static_cast<int>(c / grid.nx));
    return std::sqrt(setup.depth * setup.depth + 2.0 * (tau_x * x + tau_y * y) / setup.gravity +
                     constant) -
           setup.depth;
  };
  double low = -0.1, high = 0.1;  // bisection on C for a zero mean
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (low + high);
    double mean = 0.0;
    for (std::size_t c = 0; c < grid.size(); ++c) mean += exact(c, mid);
    (mean > 0.0 ? high : low) = mid;
  }
  double max_speed = 0.0, max_difference = 0.0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    max_speed = std::max(max_speed, std::hypot(fields.vx[c], fields.vy[c]));
    max_difference = std::max(max_difference, std::abs(fields.eta[c] - exact(c, low)));
  }
  EXPECT_LT(max_speed, 1e-3);  // the 3 h ramp leaves ~1e-4 m/s of seiche at 25 h
  // A residual speed v moves the surface by about b0 v / c ~ 5e-5 m.
  EXPECT_LT(max_difference, 1e-4);
  const LakeSummary summary = summarise_lake(setup, fields);
  const double expected_slope = wind_coefficient(speed) * speed * speed / (setup.gravity * 2.0);
  EXPECT_NEAR(std::hypot(summary.slope_x, summary.slope_y) / expected_slope, 1.0, 0.01);
  EXPECT_NEAR(expected_slope, 2.06e-5, 0.005e-5);
  EXPECT_NEAR(fields.final_volume / fields.initial_volume, 1.0, 1e-12);
}

TEST(LakeGridSlopeBed, DrivesOneGyreAtAboutTwoTenthsOfAMetrePerSecond) {
  const LakeSetup setup = coarse(LakeBed::Slope);
  const LakeSummary summary = summarise_lake(setup, run_lake(setup));
  ASSERT_EQ(summary.gyres.size(), 1u);
  EXPECT_GT(summary.max_speed, 0.12);
  EXPECT_LT(summary.max_speed, 0.3);
}

TEST(LakeGridDoubleBed, DrivesTwoCounterRotatingGyresEitherSideOfTheCentreLine) {
  const LakeSetup setup = coarse(LakeBed::Double);
  const LakeSummary summary = summarise_lake(setup, run_lake(setup));
  ASSERT_EQ(summary.gyres.size(), 2u);
  EXPECT_EQ(summary.gyres[0].sign * summary.gyres[1].sign, -1);
  EXPECT_LT((summary.gyres[0].x - 1000.0) * (summary.gyres[1].x - 1000.0), 0.0);
  EXPECT_GT(summary.max_speed, 0.12);
  EXPECT_LT(summary.max_speed, 0.3);
}

TEST(LakeGridEllipse, DrivesADoubleGyreAndASetupNearLinearTheory) {
  const LakeSetup setup = coarse(LakeBed::Ellipse);
  const LakeFields fields = run_lake(setup);
  const LakeSummary summary = summarise_lake(setup, fields);
  ASSERT_EQ(summary.gyres.size(), 2u);
  EXPECT_EQ(summary.gyres[0].sign * summary.gyres[1].sign, -1);
  // docs/numerics.md: linear theory gives 4.3-4.6 cm along the NW-SE chord.
  EXPECT_GT(summary.chord_setup, 0.035);
  EXPECT_LT(summary.chord_setup, 0.05);
  EXPECT_NEAR(fields.final_volume / fields.initial_volume, 1.0, 1e-12);
}

TEST(LakeGridEllipse, LakeAtRestStaysExactlyAtRest) {
  LakeSetup setup = coarse(LakeBed::Ellipse);
  setup.wind_x = setup.wind_y = 0.0;
  setup.end_time = 3600.0;
  const LakeFields fields = run_lake(setup);
  for (std::size_t c = 0; c < fields.grid.size(); ++c) {
    EXPECT_EQ(fields.vx[c], 0.0);
    EXPECT_EQ(fields.vy[c], 0.0);
    EXPECT_EQ(fields.eta[c], 0.0);
  }
}

TEST(LakeGridWindSeries, ASeriesOfTheConstantWindGivesTheConstantWindsRunBitwise) {
  LakeSetup constant = coarse(LakeBed::Slope);
  constant.end_time = 6 * 3600.0;
  LakeSetup from_series = constant;
  from_series.wind_series.emplace(series::TimeSeries{{0.0, 6 * 3600.0}, {-10.0, -10.0}},
                                  series::TimeSeries{{0.0, 6 * 3600.0}, {10.0, 10.0}});
  const LakeFields a = run_lake(constant), b = run_lake(from_series);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
}

TEST(LakeGridWindSeries, ASeriesWindStressIsTheLawAtTheInterpolatedWind) {
  LakeSetup setup = coarse(LakeBed::Slope);
  setup.wind_series.emplace(series::TimeSeries{{0.0, 100.0}, {0.0, 20.0}},
                            series::TimeSeries{{0.0, 100.0}, {8.0, -20.0}});
  // At t = 25: w = (5, 1), |w| = sqrt(26) below 5.6 m/s, so k_v = 1.2e-6.
  const auto [x, y] = wind_stress_at(setup, 25.0);
  EXPECT_DOUBLE_EQ(x, 1.2e-6 * std::sqrt(26.0) * 5.0);
  EXPECT_DOUBLE_EQ(y, 1.2e-6 * std::sqrt(26.0) * 1.0);
  EXPECT_THROW(wind_stress_at(setup, 100.5), std::runtime_error);
}

TEST(LakeGridWindSeries, SnapshotsAreTheStatesOfRunsThatStopThere) {
  // A snapshot shortens the step that reaches it, as the end of a run does: the run with
  // snapshots at 1 h and 2.5 h passes through the state of the run that ends at 1 h, and of
  // the run with a snapshot at 1 h that ends at 2.5 h.
  LakeSetup setup = coarse(LakeBed::Slope);
  setup.end_time = 4 * 3600.0;
  setup.snapshot_times = {3600.0, 2.5 * 3600.0};
  const std::vector<LakeFields> snapshots = run_lake_snapshots(setup);
  ASSERT_EQ(snapshots.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    LakeSetup stopped = coarse(LakeBed::Slope);
    stopped.end_time = setup.snapshot_times[k];
    stopped.snapshot_times.assign(setup.snapshot_times.begin(), setup.snapshot_times.begin() + k);
    const LakeFields alone = run_lake(stopped);
    EXPECT_EQ(snapshots[k].time, stopped.end_time);
    EXPECT_EQ(snapshots[k].steps, alone.steps) << k;
    EXPECT_EQ(snapshots[k].eta, alone.eta) << k;
    EXPECT_EQ(snapshots[k].vx, alone.vx) << k;
    EXPECT_EQ(snapshots[k].vy, alone.vy) << k;
  }
  EXPECT_EQ(snapshots[2].time, setup.end_time);
}

TEST(LakeGridProbes, RecordTheSurfaceOfTheirCellsAtTheAskedIntervals) {
  // A probe is its cell's eta: at every snapshot its last sample is the snapshot's cell value.
  LakeSetup setup = coarse(LakeBed::Slope);
  setup.end_time = 3 * 3600.0;
  setup.snapshot_times = {3600.0};
  setup.probe_points = {{330.0, 250.0}, {1420.0, 870.0}};
  setup.probe_interval = 600.0;
  const std::vector<LakeFields> snapshots = run_lake_snapshots(setup);
  ASSERT_EQ(snapshots.size(), 2u);
  for (const LakeFields& fields : snapshots) {
    const LakeProbes& probes = fields.probes;
    ASSERT_FALSE(probes.times.empty());
    EXPECT_EQ(probes.times.back(), fields.time);  // the snapshot times are multiples of 600 s
    for (std::size_t p = 0; p < setup.probe_points.size(); ++p) {
      const auto [x, y] = setup.probe_points[p];
      const int i = static_cast<int>(std::floor((x - fields.grid.origin_x) / fields.grid.spacing));
      const int j = static_cast<int>(std::floor((y - fields.grid.origin_y) / fields.grid.spacing));
      EXPECT_EQ(probes.eta.back()[p], fields.eta[fields.grid.index(i, j)]) << p;
    }
  }
  // t = 0 (still water), then one sample at the first step at or past each 600 s.
  const LakeProbes& probes = snapshots.back().probes;
  EXPECT_EQ(probes.times.front(), 0.0);
  EXPECT_EQ(probes.eta.front(), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(probes.times.size(), 1u + 18u);
  for (std::size_t k = 1; k < probes.times.size(); ++k) {
    EXPECT_GE(probes.times[k], 600.0 * static_cast<double>(k) - 1e-9) << k;
    EXPECT_LT(probes.times[k] - probes.times[k - 1], 1200.0) << k;
  }
  setup.probe_points = {{1e6, 0.0}};
  EXPECT_THROW(run_lake(setup), std::runtime_error);
}

}  // namespace
}  // namespace seiche::reference
