// Numerical-stability extremes (issue 7; docs/stability.md): the wet and dry dam breaks, a
// 30 m/s wind on the ellipse, a 0.5 m deep flat lake, the lake at rest on a lattice jittered by
// up to 25 % of dx, and 72 h of the ellipse. Every frame of every run is judged by check_run
// (run_checks.hpp): values finite, no particle lost or outside the basin, and in the runs
// without wind E(t) - E(0) <= 1 % of E(0) - E_rest.
// Built twice: with STRESS_QUICK (label `stress`, run by ./test.sh) at coarse spacings and short
// end times, and without it (labels `stress;long`, ./test.sh -L long) at the cases' spacings
// and the durations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_checks.hpp"
#include "stress_support.hpp"

namespace {

using namespace seiche;
using namespace seiche::stress_test;

constexpr double kGravity = 9.81;  // the cases' g

// The two builds register their tests under different suite names (StressDamBreak and
// StressDamBreakLong, ...), so that ctest never sees one name twice.
#ifdef STRESS_QUICK
#define STRESS_SUITE(name) name
const std::string kMode = "quick";
const std::string kWetSpacing = "L/200", kDrySpacing = "x0/200";
const std::string kEllipseSpacing = "100", kSquareSpacing = "side/20";
const std::string kWindDuration = "6*3600", kShallowDuration = "6*3600";
const std::string kLongRunDuration = "72*3600";  // 72 h, at the coarse spacing
// The jittered lake at rest, quick: 5 h of the 25 h, so the 1e-3 m/s reached within 25 h is
// asked in proportion, 5 times larger at a fifth of the time.
const std::string kRestDuration = "5*3600";
constexpr double kRestSpeedBound = 5e-3;
#else
#define STRESS_SUITE(name) name##Long
const std::string kMode = "long";
const std::string kWetSpacing = "L/800", kDrySpacing = "x0/800";
const std::string kEllipseSpacing = "25", kSquareSpacing = "side/55";  // the cases' defaults
const std::string kWindDuration = "25*3600", kShallowDuration = "25*3600";
const std::string kLongRunDuration = "72*3600";
const std::string kRestDuration = "25*3600";
constexpr double kRestSpeedBound = 1e-3;
#endif

double ellipse_bed(double x, double y) { return 2e-6 * (x * x + 0.25 * y * y) - 2; }
Basin elliptic_basin() { return ellipse(700, 1250, ellipse_bed, 1e-9); }

TEST(STRESS_SUITE(StressDamBreak), WetDamBreakStaysFiniteInsideTheChannelAndGainsNoEnergy) {
  const RunResult& run = run_once(shipped_case("dam_break_1d"),
                                  {{"dx", kWetSpacing}, {"frames", "25"}}, "wet_" + kMode);
  check_run(run, "dam_break_1d", channel(2, 1e-12), kGravity, true, "dam_break_1d " + kMode);
}

TEST(STRESS_SUITE(StressDamBreak), DryDamBreakStaysFiniteInsideTheChannelAndGainsNoEnergy) {
  const RunResult& run = run_once(shipped_case("dam_break_dry_1d"),
                                  {{"dx", kDrySpacing}, {"frames", "25"}}, "dry_" + kMode);
  check_run(run, "dam_break_dry_1d", channel(10, 1e-12), kGravity, true,
            "dam_break_dry_1d " + kMode);
}

TEST(STRESS_SUITE(StressLake), EllipseUnderA30MetrePerSecondWindStaysFiniteAndInside) {
  // 30 m/s from the south-east (the default wind's direction, north-west, at 30 m/s).
  const std::string component = std::to_string(30 / std::sqrt(2.0));
  const RunResult& run = run_once(
      shipped_case("lake_ellipse"),
      {{"dx", kEllipseSpacing}, {"t_end", kWindDuration}, {"wx", "-" + component},
       {"wy", component}, {"frames", "12"}},
      "wind30_" + kMode);
  check_run(run, "lake_ellipse", elliptic_basin(), kGravity, false, "lake_ellipse wind 30 " + kMode);
}

TEST(STRESS_SUITE(StressLake), HalfMetreDeepFlatLakeStaysFiniteAndInside) {
  const RunResult& run = run_once(
      shipped_case("lake_square_flat"),
      {{"dx", kSquareSpacing}, {"depth", "0.5"}, {"t_end", kShallowDuration}, {"frames", "12"}},
      "shallow_" + kMode);
  check_run(run, "lake_square_flat", square(2000, 0.5, 1e-9), kGravity, false,
            "lake_square_flat depth 0.5 " + kMode);
}

TEST(STRESS_SUITE(StressLake), EllipseOver72HoursStaysFiniteAndInside) {
  const RunResult& run =
      run_once(shipped_case("lake_ellipse"),
               {{"dx", kEllipseSpacing}, {"t_end", kLongRunDuration}, {"frames", "12"}},
               "ellipse72_" + kMode);
  check_run(run, "lake_ellipse", elliptic_basin(), kGravity, false, "lake_ellipse 72 h " + kMode);
}

/// lake_at_rest.xml with its lattice jittered by up to 25 % of dx: `jitter` is an attribute of
/// <particles>, not a parameter, so the test runs a local copy.
const RunResult& jittered_lake_run() {
  static const std::string path = write_case_copy(
      shipped_case("lake_at_rest"),
      {{"<particles name=\"water\" spacing=\"dx\"", "<particles name=\"water\" spacing=\"dx\" jitter=\"0.25\""}},
      "lake_at_rest_jittered.xml");
  return run_once(path, {{"dx", kEllipseSpacing}, {"t_end", kRestDuration}, {"frames", "25"}},
                  "jittered_rest_" + kMode);
}

// The jittered lake at rest needs a fill that keeps every particle inside the wall (pinned by
// JitteredFill.*) and the lake model's kernel-sum regularisation, without which the disorder grows
// into currents (docs/validation.md, "Lake model").
TEST(STRESS_SUITE(StressLakeAtRest), JitteredLatticeStaysFiniteInsideAndGainsNoEnergy) {
  check_run(jittered_lake_run(), "lake_at_rest_jittered", elliptic_basin(), kGravity, true,
            "lake_at_rest jitter 0.25 " + kMode);
}

TEST(STRESS_SUITE(StressLakeAtRest), JitteredLatticeSettlesBelowTheSpeedBound) {
  const RunFigures figures = check_run(jittered_lake_run(), "lake_at_rest_jittered",
                                       elliptic_basin(), kGravity, false,
                                       "lake_at_rest jitter 0.25 speed " + kMode);
  EXPECT_LT(figures.final_max_speed, kRestSpeedBound) << "at t = " << figures.final_time;
}

}  // namespace
