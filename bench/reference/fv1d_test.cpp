// The finite-volume reference against the exact Stoker solution and the baseline table of
// docs/numerics.md (an independent computation), and its conservation.
#include "reference/fv1d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "support/error_metrics.hpp"
#include "support/exact_solutions.hpp"

namespace seiche::reference {
namespace {

const test_support::StokerSolution kStoker({1.0, 0.5, 1.0, 9.81});
const auto kDam = [](double x) { return x < 1.0 ? 1.0 : 0.5; };

double l1_error(Fv1dScheme scheme, int cells) {
  const auto run = solve_shallow_water_1d({cells, 2.0, 0.9, 9.81, scheme}, kDam, 0.1);
  return test_support::l1_error_cell_averages(
      run.edges, run.depth, [](double x) { return kStoker.depth(x, 0.1); }, kStoker.kinks(0.1));
}

TEST(ReferenceFv1d, BothSchemesConvergeAndMusclHancockIsTheMoreAccurate) {
  // docs/reference-solvers.md compares the measured table with docs/numerics.md. Scheme properties:
  // the error falls under every refinement, at an observed L1 order between 0.7 and 1.1 (a
  // shock and a rarefaction: first order is 1 for the shock and less in the smeared fan), and the
  // second-order scheme is at least twice as accurate from N = 200 on.
  double previous_first = 0.0, previous_muscl = 0.0;
  for (int cells : {100, 200, 400, 800}) {
    const double first = l1_error(Fv1dScheme::FirstOrder, cells);
    const double muscl = l1_error(Fv1dScheme::MusclHancock, cells);
    EXPECT_LT(muscl, first) << "N = " << cells;
    if (cells >= 200) {
      EXPECT_LT(2.0 * muscl, first) << "N = " << cells;
      const double first_order = std::log2(previous_first / first);
      EXPECT_GT(first_order, 0.7) << "N = " << cells;
      EXPECT_LT(first_order, 1.1) << "N = " << cells;
      EXPECT_GT(std::log2(previous_muscl / muscl), 0.7) << "N = " << cells;
    }
    previous_first = first;
    previous_muscl = muscl;
  }
}

TEST(ReferenceFv1d, MiddleStateOfTheFineRunMatchesStoker) {
  // Inside the plateau between fan tail (x = 1.05) and shock (x = 1.296) the MUSCL run at
  // N = 800 holds h_m to 1e-3.
  const auto run =
      solve_shallow_water_1d({800, 2.0, 0.9, 9.81, Fv1dScheme::MusclHancock}, kDam, 0.1);
  for (std::size_t i = 0; i < run.depth.size(); ++i) {
    const double x = 0.5 * (run.edges[i] + run.edges[i + 1]);
    if (x < 1.12 || x > 1.26) continue;
    EXPECT_NEAR(run.depth[i], kStoker.middle_depth(), 1e-3) << "x = " << x;
    EXPECT_NEAR(run.velocity[i], kStoker.middle_velocity(), 2e-3) << "x = " << x;
  }
}

TEST(ReferenceFv1d, ConservesMassToRoundingAndLandsOnTheEndTime) {
  for (auto scheme : {Fv1dScheme::FirstOrder, Fv1dScheme::MusclHancock}) {
    const auto run = solve_shallow_water_1d({200, 2.0, 0.9, 9.81, scheme}, kDam, 0.5);
    const double mass = std::accumulate(run.depth.begin(), run.depth.end(), 0.0) * 2.0 / 200;
    EXPECT_NEAR(mass, 1.0 * 1.0 + 0.5 * 1.0, 1e-13);
    EXPECT_DOUBLE_EQ(run.time, 0.5);
  }
}

TEST(ReferenceFv1d, LakeAtRestStaysAtRest) {
  const auto run = solve_shallow_water_1d(
      {50, 2.0, 0.9, 9.81, Fv1dScheme::MusclHancock}, [](double) { return 0.7; }, 1.0);
  for (std::size_t i = 0; i < run.depth.size(); ++i) {
    EXPECT_DOUBLE_EQ(run.depth[i], 0.7);
    EXPECT_EQ(run.velocity[i], 0.0);
  }
}

}  // namespace
}  // namespace seiche::reference
