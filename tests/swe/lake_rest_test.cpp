// Acceptance of xml_cases/lake_at_rest.xml and xml_cases/lake_square_flat.xml (issue 5), 25 h:
// - the lake at rest (elliptic bed, no wind): max speed below 1e-3 m/s and max |eta| below 1 mm
//   at every output time (docs/numerics.md trap 1);
// - the flat square lake: max speed below 1e-3 m/s at 25 h, and the plane fitted to the surface
//   of the particles at least 2 dx from the walls has the slope k_v |w| w / (g b0) within 3 % in
//   size and 2 degrees in direction (docs/numerics.md "What the lakes must show"), at the default
//   wind and depth, at depth = 1 m and at two other winds.
// Built twice: with SWE_LAKE_COARSE (label swe, run by default: both lakes at coarser spacings
// than their defaults, so that the suite stays fast) and without it (label long: every test at
// the cases' defaults).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lake_measures.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

#ifdef SWE_LAKE_COARSE
const std::string kEllipseSpacing = "50";       // about 1100 particles
const std::string kSquareSpacing = "side/30";   // 900 particles
constexpr double kSquareDx = 2000.0 / 30;
const std::string kSuffix = "_coarse";
#define SWE_LAKE_AT_REST_SUITE SweLakeAtRestCoarse
#define SWE_LAKE_FLAT_SUITE SweLakeFlatCoarse
#else
const std::string kEllipseSpacing = "25";       // the case's default, about 4400 particles
const std::string kSquareSpacing = "side/55";   // the case's default, 3025 particles
constexpr double kSquareDx = 2000.0 / 55;
const std::string kSuffix = "";
#define SWE_LAKE_AT_REST_SUITE SweLakeAtRest
#define SWE_LAKE_FLAT_SUITE SweLakeFlat
#endif

TEST(SWE_LAKE_AT_REST_SUITE, SpeedAndSurfaceStayAtRestAtEveryOutputTimeOver25Hours) {
  const swe_test::RunResult& run =
      swe_test::run_case_once("lake_at_rest", {{"dx", kEllipseSpacing}}, "lake_at_rest" + kSuffix);
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  const auto [worst_speed, worst_deviation] = swe_test::expect_at_rest_every_frame(run, 1e-3, 1e-3);
  std::printf("lake_at_rest dx = %s: max speed %.3e m/s, max |eta| %.3e m over 25 h\n",
              kEllipseSpacing.c_str(), worst_speed, worst_deviation);
}


/// k_v of docs/numerics.md (Dean & Dalrymple), computed independently of the case's parameter.
double wind_coefficient(double speed) {
  if (speed < 5.6) return 1.2e-6;
  const double excess = 1 - 5.6 / speed;
  return 1.2e-6 + 2.25e-6 * excess * excess;
}

void check_flat_lake(double depth, double wind_x, double wind_y, const std::string& label,
                     const std::string& ramp = "") {
  char wx[32], wy[32], b0[32];
  std::snprintf(wx, sizeof wx, "%.17g", wind_x);
  std::snprintf(wy, sizeof wy, "%.17g", wind_y);
  std::snprintf(b0, sizeof b0, "%.17g", depth);
  swe_test::Settings settings = {{"dx", kSquareSpacing}, {"depth", b0}, {"wx", wx}, {"wy", wy}};
  if (!ramp.empty()) settings.emplace_back("ramp", ramp);
  const swe_test::RunResult& run = swe_test::run_case_once("lake_square_flat", settings, label + kSuffix);
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "lake_square_flat");
  EXPECT_NEAR(frame.time, 25 * 3600.0, 1e-6);
  const swe_test::LakeFigures figures =
      swe_test::measure_lake(frame, swe_test::square_lake(2000), 2 * kSquareDx, 50, 3 * kSquareDx);
  const double speed = std::hypot(wind_x, wind_y);
  const double scale = wind_coefficient(speed) * speed / (9.81 * depth);
  const double expected_x = scale * wind_x, expected_y = scale * wind_y;
  const double size_error = std::hypot(figures.plane.slope[0], figures.plane.slope[1]) /
                                std::hypot(expected_x, expected_y) -
                            1;
  const double angle_error =
      std::remainder(std::atan2(figures.plane.slope[1], figures.plane.slope[0]) -
                         std::atan2(expected_y, expected_x),
                     2 * std::numbers::pi) *
      180 / std::numbers::pi;
  std::printf("lake_square_flat depth %g m, wind (%g, %g) m/s: slope (%.4e, %.4e), expected "
              "(%.4e, %.4e): size %+.2f %%, direction %+.2f deg; max speed %.2e m/s\n",
              depth, wind_x, wind_y, figures.plane.slope[0], figures.plane.slope[1], expected_x,
              expected_y, 100 * size_error, angle_error, figures.max_speed);
  EXPECT_LT(figures.max_speed, 1e-3);
  EXPECT_LT(std::abs(size_error), 0.03);
  EXPECT_LT(std::abs(angle_error), 2.0);
}

TEST(SWE_LAKE_FLAT_SUITE, SurfacePlaneBalancesWindStressAtDefaultWindAndDepth) {
  check_flat_lake(2.0, -10.0, 10.0, "lake_square_flat_default");
}

// At 1 m the default 3 h ramp rings the basin's seiche (period 2 L / sqrt(g b) = 21 min) almost
// at its largest: a linear ramp over T_r excites it in proportion to |sin(pi T_r / T)| / (pi T_r / T),
// and sin(pi 10800 / 1277) = 0.99, where at 2 m sin(pi 10800 / 903) = -0.10. Quadratic Manning
// friction hardly damps a seiche of mm/s. So the exact depth-averaged answer still moves at 25 h:
// the independent grid solver bench/reference/lake_grid (same equations, 40 m cells) gives
// 2.6e-3 m/s at 25 h with the 3 h ramp, 1.7e-3 with 4 h and 1.7e-4 with 6 h. This check therefore
// ramps the wind over 6 h, so that the 1e-3 m/s asks for the numerics and not for a physical
// seiche. (At the 3 h ramp Seiche gives 1.9e-3 m/s, beside the grid's 2.6e-3: docs/validation.md.)
TEST(SWE_LAKE_FLAT_SUITE, SurfacePlaneBalancesWindStressAtOneMetreDepthWithASixHourRamp) {
  check_flat_lake(1.0, -10.0, 10.0, "lake_square_flat_depth1_ramp6h", "6*3600");
}

TEST(SWE_LAKE_FLAT_SUITE, SurfacePlaneBalancesWindStressAtAnEasterlyBreeze) {
  // 5 m/s from the east, below the 5.6 m/s knee of k_v.
  check_flat_lake(2.0, -5.0, 0.0, "lake_square_flat_breeze");
}

TEST(SWE_LAKE_FLAT_SUITE, SurfacePlaneBalancesWindStressAtAStrongSouthWesterly) {
  check_flat_lake(2.0, 12.0, 16.0, "lake_square_flat_strong");
}

}  // namespace
