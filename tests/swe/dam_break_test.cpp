// Acceptance of xml_cases/dam_break_1d.xml (issue 5): the 1 m | 0.5 m wet dam break at t = 0.1 s
// on [0, 2] m with N = 100, 200, 400, 800 particles, against the exact Stoker solution
// (tests/support/exact_solutions.hpp) and the first-order HLL finite-volume solver of
// bench/reference (the baseline column of docs/numerics.md, recomputed here at each N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/fv1d.hpp"
#include "support/error_metrics.hpp"
#include "support/exact_solutions.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;
using test_support::PiecewiseLinear;

constexpr double kLength = 2.0;
constexpr double kEndTime = 0.1;
const test_support::DamBreakSetup kSetup{1.0, 0.5, 1.0, 9.81};
const std::vector<int> kResolutions{100, 200, 400, 800};

/// The particle depths of the last frame of a run at N particles (muscl 1 or 0).
struct Profile {
  int particles = 0;
  double time = 0.0;
  std::vector<double> x, depth;
};

Profile run_dam_break(int particles, int muscl) {
  const std::string label = "dam_break_1d_N" + std::to_string(particles) + "_muscl" +
                            std::to_string(muscl);
  const swe_test::RunResult& run = swe_test::run_case_once(
      "dam_break_1d",
      {{"dx", "2/" + std::to_string(particles)}, {"muscl", std::to_string(muscl)}}, label);
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  Profile profile;
  profile.particles = particles;
  if (run.exit_code != 0) return profile;
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "dam_break_1d");
  profile.time = frame.time;
  profile.x = frame.coordinate(0);
  profile.depth = frame.scalar.at("b");
  return profile;
}

double sph_l1(const Profile& profile) {
  const test_support::StokerSolution stoker(kSetup);
  const PiecewiseLinear interpolant(profile.x, profile.depth);
  const auto kinks = stoker.kinks(profile.time);
  return test_support::l1_error(
      interpolant, [&](double x) { return stoker.depth(x, profile.time); }, 0.0, kLength, kinks);
}

/// L1 of the first-order HLL finite volumes on N cells (docs/numerics.md "Accuracy baselines").
double finite_volume_l1(int cells) {
  reference::Fv1dSetup setup;
  setup.cells = cells;
  setup.length = kLength;
  setup.scheme = reference::Fv1dScheme::FirstOrder;
  const reference::Fv1dResult result = reference::solve_shallow_water_1d(
      setup, [](double x) { return x < kSetup.dam_position ? kSetup.depth_left : kSetup.depth_right; },
      kEndTime);
  const test_support::StokerSolution stoker(kSetup);
  return test_support::l1_error_cell_averages(
      result.edges, result.depth, [&](double x) { return stoker.depth(x, result.time); },
      stoker.kinks(result.time));
}

TEST(SweDamBreak, L1WithinFactorOfFirstOrderFiniteVolumesAtEachResolution) {
  for (int particles : kResolutions) {
    const Profile profile = run_dam_break(particles, 1);
    ASSERT_FALSE(profile.x.empty());
    EXPECT_NEAR(profile.time, kEndTime, 1e-12);
    const double sph = sph_l1(profile), fv = finite_volume_l1(particles);
    std::printf("dam_break_1d N = %d: L1 = %.4e, FV first order %.4e, ratio %.3f\n", particles,
                sph, fv, sph / fv);
    EXPECT_LE(sph, 1.2 * fv) << "N = " << particles;
    if (particles == 800) {
      EXPECT_LE(sph, fv) << "N = 800";
    }
  }
}

TEST(SweDamBreak, L1ConvergesAtRateAtLeastThreeQuarters) {
  const double coarse = sph_l1(run_dam_break(kResolutions.front(), 1));
  const double fine = sph_l1(run_dam_break(kResolutions.back(), 1));
  const double rate = std::log(coarse / fine) /
                      std::log(double(kResolutions.back()) / kResolutions.front());
  std::printf("dam_break_1d observed rate N = 100 -> 800: %.3f\n", rate);
  EXPECT_GE(rate, 0.75);
}

TEST(SweDamBreak, MedianMiddleDepthWithinHalfPercentOfStoker) {
  const test_support::StokerSolution stoker(kSetup);
  for (int particles : kResolutions) {
    const Profile profile = run_dam_break(particles, 1);
    ASSERT_FALSE(profile.x.empty());
    const double dx = kLength / particles;
    const double from = kSetup.dam_position + 3 * dx;
    const double to = kSetup.dam_position + stoker.shock_speed() * profile.time - 3 * dx;
    std::vector<double> middle;
    for (std::size_t i = 0; i < profile.x.size(); ++i)
      if (profile.x[i] > from && profile.x[i] < to) middle.push_back(profile.depth[i]);
    ASSERT_GE(middle.size(), 3u) << "N = " << particles;
    std::nth_element(middle.begin(), middle.begin() + middle.size() / 2, middle.end());
    const double median = middle[middle.size() / 2];
    std::printf("dam_break_1d N = %d: median middle depth %.6f (Stoker %.6f, %+.3f %%)\n",
                particles, median, stoker.middle_depth(),
                100 * (median / stoker.middle_depth() - 1));
    EXPECT_NEAR(median, stoker.middle_depth(), 0.005 * stoker.middle_depth()) << "N = " << particles;
  }
}

TEST(SweDamBreak, ShockWithinTwoSpacingsOfStoker) {
  const test_support::StokerSolution stoker(kSetup);
  const double level = 0.5 * (stoker.middle_depth() + kSetup.depth_right);
  for (int particles : kResolutions) {
    const Profile profile = run_dam_break(particles, 1);
    ASSERT_FALSE(profile.x.empty());
    const double dx = kLength / particles;
    const auto crossing = test_support::first_crossing(PiecewiseLinear(profile.x, profile.depth),
                                                       level, test_support::ScanDirection::FromRight);
    ASSERT_TRUE(crossing.has_value());
    const double exact = kSetup.dam_position + stoker.shock_speed() * profile.time;
    std::printf("dam_break_1d N = %d: shock at %.5f (Stoker %.5f, %+.2f dx)\n", particles,
                *crossing, exact, (*crossing - exact) / dx);
    EXPECT_NEAR(*crossing, exact, 2 * dx) << "N = " << particles;
  }
}

// docs/numerics.md "Dissipation": the MUSCL reconstruction must really be less diffusive than the
// plain pair jump, on the same error table.
TEST(SweDamBreak, MusclDissipationHasSmallerL1ThanPlainJumps) {
  for (int particles : kResolutions) {
    const double muscl = sph_l1(run_dam_break(particles, 1));
    const double plain = sph_l1(run_dam_break(particles, 0));
    std::printf("dam_break_1d N = %d: L1 MUSCL %.4e, plain %.4e\n", particles, muscl, plain);
    EXPECT_LT(muscl, plain) << "N = " << particles;
  }
}

// docs/numerics.md "Momentum" and "Dissipation": every pair force is antisymmetric, so the channel's
// momentum sum_i V_i v_i changes only by the walls' pressure forces, g (hl^2 - hr^2)/2 per unit time
// while the waves have not reached the walls; the lattice normalisation M0 makes the wall force of a
// uniform state g b^2/2. At a strong ratio (hr/hl = 0.05, where R falls twentyfold across the shock)
// the momentum at t_end is within 0.5 % of t g (hl^2 - hr^2)/2.
TEST(SweDamBreak, MomentumGrowsByTheWallForcesAtAStrongRatio) {
  const double hl = 1.0, hr = 0.05, g = 9.81;
  const swe_test::RunResult& run = swe_test::run_case_once(
      "dam_break_1d", {{"hr", "0.05"}, {"N", "200"}}, "dam_break_1d_hr0.05_N200_momentum");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  const swe_test::Table table = swe_test::read_table(run.folder + "/diagnostics.csv");
  const std::vector<double> time = table.column("t"), momentum = table.column("momentum");
  ASSERT_GE(time.size(), 2u);
  EXPECT_NEAR(time.back(), kEndTime, 1e-12);
  const double exact = time.back() * 0.5 * g * (hl * hl - hr * hr);
  std::printf("dam_break_1d hr/hl = 0.05, N = 200: momentum %.6f, t g (hl^2 - hr^2)/2 = %.6f "
              "(%+.3f %%)\n", momentum.back(), exact, 100 * (momentum.back() / exact - 1));
  EXPECT_NEAR(momentum.back(), exact, 0.005 * exact);
}

}  // namespace
