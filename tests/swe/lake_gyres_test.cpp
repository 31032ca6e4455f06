// Acceptance of the wind-driven lakes (issue 5), 25 h at the cases' defaults, against the
// independent C-grid solver of bench/reference (lake_grid: the same depth-averaged equations,
// beds and winds), run here at 25 m:
// - lake_square_slope: one gyre; lake_square_double and lake_ellipse: two counter-rotating gyres,
//   measured on the stream function of the depth-integrated flow b v on a 25 m grid interpolated
//   from the particles (tests/support/stream_function.hpp);
// - maximum speed between 0.12 and 0.3 m/s in the two sloped squares;
// - maximum speed and the stream function's extrema within 20 % of the grid reference;
// - lake_ellipse: the surface setup reported beside linear theory and the seed's 20-25 cm, and a
//   resolution study at about 2250, 4500 and 9000 particles (max speed and setup change by less
//   than 10 % between the two finest).
// Label long: each lake takes minutes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lake_grid_figures.hpp"
#include "lake_measures.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

struct Comparison {
  swe_test::LakeFigures sph, grid;
};

swe_test::LakeFigures grid_reference(reference::LakeBed bed) {
  reference::LakeSetup setup;
  setup.bed = bed;
  setup.spacing = 25.0;
  return swe_test::grid_figures(reference::run_lake(setup));
}

Comparison compare(const std::string& case_name, reference::LakeBed bed,
                   const swe_test::LakeShape& shape, double particle_spacing,
                   const swe_test::Settings& settings = {}, const std::string& label = "") {
  Comparison comparison;
  const swe_test::RunResult& run =
      swe_test::run_case_once(case_name, settings, label.empty() ? case_name : label);
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  if (run.exit_code != 0) return comparison;
  const swe_test::Frame frame = swe_test::read_frame(run.folder, case_name);
  EXPECT_NEAR(frame.time, 25 * 3600.0, 1e-6);
  comparison.sph =
      swe_test::measure_lake(frame, shape, 2 * particle_spacing, 25.0, 2 * particle_spacing);
  comparison.grid = grid_reference(bed);
  const auto print = [](const char* who, const swe_test::LakeFigures& f) {
    std::printf("  %-5s max speed %.4f m/s, psi in [%.2f, %.2f] m^3/s, %zu gyre(s):", who,
                f.max_speed, f.psi_min, f.psi_max, f.gyres.size());
    for (const auto& gyre : f.gyres)
      std::printf(" %s at (%.0f, %.0f)", gyre.sign > 0 ? "ccw" : "cw", gyre.x, gyre.y);
    std::printf("\n");
  };
  std::printf("%s:\n", case_name.c_str());
  print("SPH", comparison.sph);
  print("grid", comparison.grid);
  return comparison;
}

TEST(SweLakeGyres, SlopedSquareTurnsOneGyreLikeTheGridReference) {
  const Comparison c = compare("lake_square_slope", reference::LakeBed::Slope,
                               swe_test::square_lake(2000), 2000.0 / 55);
  ASSERT_EQ(c.grid.gyres.size(), 1u);
  ASSERT_EQ(c.sph.gyres.size(), 1u);
  EXPECT_EQ(c.sph.gyres[0].sign, c.grid.gyres[0].sign);
  EXPECT_GE(c.sph.max_speed, 0.12);
  EXPECT_LE(c.sph.max_speed, 0.3);
  swe_test::expect_within(c.sph.max_speed, c.grid.max_speed, 0.2, "max speed");
  swe_test::expect_within(c.sph.gyres[0].extremum, c.grid.gyres[0].extremum, 0.2, "psi extremum");
}

TEST(SweLakeGyres, DoubleSlopedSquareTurnsTwoCounterRotatingGyresLikeTheGridReference) {
  const Comparison c = compare("lake_square_double", reference::LakeBed::Double,
                               swe_test::square_lake(2000), 2000.0 / 55);
  ASSERT_EQ(c.grid.gyres.size(), 2u);
  ASSERT_EQ(c.sph.gyres.size(), 2u);
  EXPECT_EQ(c.sph.gyres[0].sign * c.sph.gyres[1].sign, -1);
  EXPECT_GE(c.sph.max_speed, 0.12);
  EXPECT_LE(c.sph.max_speed, 0.3);
  swe_test::expect_within(c.sph.max_speed, c.grid.max_speed, 0.2, "max speed");
  swe_test::expect_within(c.sph.psi_max, c.grid.psi_max, 0.2, "psi max");
  swe_test::expect_within(c.sph.psi_min, c.grid.psi_min, 0.2, "psi min");
}

TEST(SweLakeGyres, EllipseTurnsTwoCounterRotatingGyresLikeTheGridReference) {
  const Comparison c = compare("lake_ellipse", reference::LakeBed::Ellipse,
                               swe_test::elliptic_lake(700, 1250), 25.0);
  ASSERT_EQ(c.grid.gyres.size(), 2u);
  ASSERT_EQ(c.sph.gyres.size(), 2u);
  EXPECT_EQ(c.sph.gyres[0].sign * c.sph.gyres[1].sign, -1);
  swe_test::expect_within(c.sph.max_speed, c.grid.max_speed, 0.2, "max speed");
  swe_test::expect_within(c.sph.psi_max, c.grid.psi_max, 0.2, "psi max");
  swe_test::expect_within(c.sph.psi_min, c.grid.psi_min, 0.2, "psi min");
  // Reported, not asserted (docs/numerics.md "What the lakes must show": do not tune to the
  // seed's figure).
  std::printf("lake_ellipse setup (max - min eta): SPH %.4f m; linear theory 0.043-0.046 m along "
              "the NW-SE chord, 0.054 m for a planar surface over the lake; seed 0.20-0.25 m\n",
              c.sph.eta_range);
}

TEST(SweLakeGyres, EllipseMaxSpeedAndSetupChangeLessThanTenPercentBetweenTheTwoFinest) {
  const swe_test::LakeShape shape = swe_test::elliptic_lake(700, 1250);
  double speed[3], setup[3];
  const char* spacing[3] = {"35.36", "25", "17.68"};  // about 2250, 4400, 9000 particles
  for (int k = 0; k < 3; ++k) {
    const std::string label = std::string("lake_ellipse_dx") + spacing[k];
    const swe_test::RunResult& run =
        swe_test::run_case_once("lake_ellipse", {{"dx", spacing[k]}}, label == "lake_ellipse_dx25" ? "lake_ellipse" : label);
    ASSERT_EQ(run.exit_code, 0) << run.errors;
    const swe_test::Frame frame = swe_test::read_frame(run.folder, "lake_ellipse");
    const swe_test::LakeFigures figures =
        swe_test::measure_lake(frame, shape, 2 * std::stod(spacing[k]), 25.0, 2 * std::stod(spacing[k]));
    speed[k] = figures.max_speed;
    setup[k] = figures.eta_range;
    std::printf("lake_ellipse dx = %s m (%zu particles): max speed %.4f m/s, setup %.4f m\n",
                spacing[k], frame.size(), speed[k], setup[k]);
  }
  EXPECT_LT(std::abs(speed[2] / speed[1] - 1), 0.1);
  EXPECT_LT(std::abs(setup[2] / setup[1] - 1), 0.1);
}

}  // namespace
