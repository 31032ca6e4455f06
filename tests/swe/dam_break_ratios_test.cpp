// Acceptance of xml_cases/dam_break_1d.xml at every depth ratio (issue 22): hl = 1 m and
// hr/hl = 0.5, 0.2, 0.05, 0.01, dam at x0 = 1 on [0, 2] m, t = 0.1 s, N = 100, 200, 400, 800
// particles, against the exact Stoker solution (tests/support/exact_solutions.hpp) and the
// first-order HLL finite volumes of bench/reference computed here at the same N and ratio
// (docs/validation.md, "dam_break_1d at every depth ratio"). Label long: 16 runs.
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
constexpr double kDepthLeft = 1.0;
constexpr double kDam = 1.0;
const std::vector<int> kResolutions{100, 200, 400, 800};

/// What the tests judge of one run at one depth ratio and resolution.
struct Figures {
  double sph_l1 = NAN, fv_l1 = NAN;
  double median_middle = NAN;  ///< median particle depth in (tail + 3 dx, shock - 3 dx)
  double shock = NAN;          ///< rightmost crossing of (h_m + hr)/2
  double exact_shock = NAN;
};

std::string ratio_text(double ratio) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", ratio);
  return text;
}

Figures measure(double ratio, int particles) {
  const double hr = ratio * kDepthLeft;
  const test_support::DamBreakSetup setup{kDepthLeft, hr, kDam, 9.81};
  const test_support::StokerSolution stoker(setup);
  const std::string label = "dam_break_1d_hr" + ratio_text(ratio) + "_N" + std::to_string(particles);
  const swe_test::RunResult& run = swe_test::run_case_once(
      "dam_break_1d", {{"hr", ratio_text(hr)}, {"N", std::to_string(particles)}}, label);
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  Figures figures;
  if (run.exit_code != 0) return figures;
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "dam_break_1d");
  EXPECT_NEAR(frame.time, kEndTime, 1e-12);
  const std::vector<double> x = frame.coordinate(0), depth = frame.scalar.at("b");
  const PiecewiseLinear interpolant(x, depth);
  figures.sph_l1 = test_support::l1_error(
      interpolant, [&](double y) { return stoker.depth(y, frame.time); }, 0.0, kLength,
      stoker.kinks(frame.time));

  reference::Fv1dSetup fv_setup;
  fv_setup.cells = particles;
  fv_setup.length = kLength;
  fv_setup.scheme = reference::Fv1dScheme::FirstOrder;
  const reference::Fv1dResult fv = reference::solve_shallow_water_1d(
      fv_setup, [&](double y) { return y < kDam ? kDepthLeft : hr; }, kEndTime);
  figures.fv_l1 = test_support::l1_error_cell_averages(
      fv.edges, fv.depth, [&](double y) { return stoker.depth(y, fv.time); },
      stoker.kinks(fv.time));

  const double dx = kLength / particles;
  const double tail = kDam + (stoker.middle_velocity() - stoker.middle_celerity()) * frame.time;
  figures.exact_shock = kDam + stoker.shock_speed() * frame.time;
  std::vector<double> middle;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] > tail + 3 * dx && x[i] < figures.exact_shock - 3 * dx) middle.push_back(depth[i]);
  if (middle.size() >= 3) {
    std::nth_element(middle.begin(), middle.begin() + middle.size() / 2, middle.end());
    figures.median_middle = middle[middle.size() / 2];
  }
  const auto crossing = test_support::first_crossing(
      interpolant, 0.5 * (stoker.middle_depth() + hr), test_support::ScanDirection::FromRight);
  if (crossing) figures.shock = *crossing;
  std::printf("hr/hl = %-5s N = %3d: L1 %.4e, FV first order %.4e (ratio %.3f), median middle "
              "depth %.6f (Stoker %.6f, %+.3f %%), shock %+.2f dx\n",
              ratio_text(ratio).c_str(), particles, figures.sph_l1, figures.fv_l1,
              figures.sph_l1 / figures.fv_l1, figures.median_middle, stoker.middle_depth(),
              100 * (figures.median_middle / stoker.middle_depth() - 1),
              (figures.shock - figures.exact_shock) / dx);
  return figures;
}

class SweDamBreakRatios : public ::testing::TestWithParam<double> {};

TEST_P(SweDamBreakRatios, L1WithinFactorOfFirstOrderFiniteVolumesAndBelowItAt800) {
  for (int particles : kResolutions) {
    const Figures figures = measure(GetParam(), particles);
    EXPECT_LE(figures.sph_l1, 1.2 * figures.fv_l1) << "N = " << particles;
    if (particles == 800) EXPECT_LE(figures.sph_l1, figures.fv_l1) << "N = 800";
  }
}

TEST_P(SweDamBreakRatios, L1ConvergesAtRateAtLeastThreeQuarters) {
  const double coarse = measure(GetParam(), kResolutions.front()).sph_l1;
  const double fine = measure(GetParam(), kResolutions.back()).sph_l1;
  const double rate =
      std::log(coarse / fine) / std::log(double(kResolutions.back()) / kResolutions.front());
  std::printf("hr/hl = %s: observed rate N = 100 -> 800: %.3f\n", ratio_text(GetParam()).c_str(),
              rate);
  EXPECT_GE(rate, 0.75);
}

TEST_P(SweDamBreakRatios, MedianMiddleDepthWithinHalfPercentOfStokerAt800) {
  const test_support::StokerSolution stoker({kDepthLeft, GetParam() * kDepthLeft, kDam, 9.81});
  const Figures figures = measure(GetParam(), 800);
  ASSERT_FALSE(std::isnan(figures.median_middle));
  EXPECT_NEAR(figures.median_middle, stoker.middle_depth(), 0.005 * stoker.middle_depth());
}

TEST_P(SweDamBreakRatios, ShockWithinTwoSpacingsOfStoker) {
  for (int particles : kResolutions) {
    const Figures figures = measure(GetParam(), particles);
    ASSERT_FALSE(std::isnan(figures.shock)) << "N = " << particles;
    EXPECT_NEAR(figures.shock, figures.exact_shock, 2 * kLength / particles) << "N = " << particles;
  }
}

INSTANTIATE_TEST_SUITE_P(DepthRatios, SweDamBreakRatios, ::testing::Values(0.5, 0.2, 0.05, 0.01),
                         [](const ::testing::TestParamInfo<double>& info) {
                           std::string name = "hr" + ratio_text(info.param);
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

}  // namespace
