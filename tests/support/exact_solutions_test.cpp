// Stoker and Ritter: the check values of docs/numerics.md, and properties derived independently of
// the implementation (jump conditions, Riemann invariants, conservation of mass and momentum).
#include "support/exact_solutions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/error_metrics.hpp"

namespace seiche::test_support {
namespace {

constexpr double kGravity = 9.81;

TEST(ExactStoker, MiddleStateMatchesNumericsCheckValuesFor1And05) {
  const StokerSolution stoker({1.0, 0.5, 1.0, kGravity});
  // Values printed to 6 and 5 significant digits: within half a unit of the last digit.
  EXPECT_NEAR(stoker.middle_depth(), 0.726920, 5e-7);
  EXPECT_NEAR(stoker.middle_velocity(), 0.923364, 5e-7);
  EXPECT_NEAR(stoker.shock_speed(), 2.9579, 5e-5);
}

TEST(ExactStoker, MiddleStateMatchesNumericsCheckValuesFor10And5) {
  const StokerSolution stoker({10.0, 5.0, 1000.0, kGravity});
  EXPECT_NEAR(stoker.middle_depth(), 7.26920, 5e-6);
  EXPECT_NEAR(stoker.middle_velocity(), 2.91993, 5e-6);
  EXPECT_NEAR(stoker.shock_speed(), 9.35376, 5e-6);
}

TEST(ExactStoker, MiddleCelerityMatchesNumericsCheckValueForStrongRatio) {
  const StokerSolution stoker({0.005, 0.001, 0.0, kGravity});
  EXPECT_NEAR(stoker.middle_celerity(), 0.1578324867, 5e-11);
}

TEST(ExactStoker, ShockSatisfiesRankineHugoniotForMassAndMomentum) {
  for (double hr : {0.9, 0.5, 0.1, 1e-3}) {
    const double hl = 1.0;
    const StokerSolution stoker({hl, hr, 0.0, kGravity});
    const double h = stoker.middle_depth(), u = stoker.middle_velocity(), s = stoker.shock_speed();
    // s [h] = [h u] and s [h u] = [h u^2 + g h^2 / 2] across the shock into still water.
    EXPECT_NEAR(s * (h - hr), h * u, 1e-12) << "hr = " << hr;
    EXPECT_NEAR(s * h * u, h * u * u + 0.5 * kGravity * (h * h - hr * hr), 1e-11) << "hr = " << hr;
  }
}

TEST(ExactStoker, FanCarriesTheLeftRiemannInvariantAndJoinsTheMiddleState) {
  const StokerSolution stoker({1.0, 0.5, 1.0, kGravity});
  const double t = 0.1, cl = std::sqrt(kGravity);
  const auto kinks = stoker.kinks(t);
  for (int k = 0; k <= 20; ++k) {
    const double x = kinks[0] + (kinks[1] - kinks[0]) * k / 20.0 * (1.0 - 1e-12);
    const auto state = stoker.at(x, t);
    EXPECT_NEAR(state.velocity + 2.0 * std::sqrt(kGravity * state.depth), 2.0 * cl, 1e-12);
    // The fan is the C+ characteristic family: xi = u - c.
    EXPECT_NEAR((x - 1.0) / t, state.velocity - std::sqrt(kGravity * state.depth), 1e-9);
  }
  EXPECT_NEAR(stoker.depth(kinks[1] - 1e-12, t), stoker.middle_depth(), 1e-9);
  EXPECT_NEAR(stoker.depth(kinks[0] + 1e-12, t), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(stoker.depth(kinks[2] + 1e-9, t), 0.5);
  EXPECT_DOUBLE_EQ(stoker.depth(kinks[2] - 1e-9, t), stoker.middle_depth());
}

TEST(ExactStoker, ConservesMassAndGainsMomentumAtTheRateOfThePressureForce) {
  const double hl = 1.0, hr = 0.5, x0 = 1.0, begin = -5.0, end = 5.0;
  const StokerSolution stoker({hl, hr, x0, kGravity});
  const double initial_mass = hl * (x0 - begin) + hr * (end - x0);
  for (double t : {0.05, 0.1, 0.5}) {
    const auto kinks = stoker.kinks(t);
    double mass = 0.0, momentum = 0.0;
    std::vector<double> points{begin, kinks[0], kinks[1], kinks[2], end};
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      mass += integrate_adaptive([&](double x) { return stoker.depth(x, t); }, points[k],
                                 points[k + 1]);
      momentum +=
          integrate_adaptive([&](double x) { return stoker.depth(x, t) * stoker.velocity(x, t); },
                             points[k], points[k + 1]);
    }
    EXPECT_NEAR(mass, initial_mass, 1e-11) << "t = " << t;
    // d/dt integral(h u) = g (hl^2 - hr^2) / 2: the net pressure force at the far ends.
    EXPECT_NEAR(momentum, t * 0.5 * kGravity * (hl * hl - hr * hr), 1e-11) << "t = " << t;
  }
}

TEST(ExactStoker, RejectsDepthsThatAreNotAWetDamBreak) {
  EXPECT_THROW(StokerSolution({0.5, 1.0, 0.0, kGravity}), std::invalid_argument);
  EXPECT_THROW(StokerSolution({1.0, 0.0, 0.0, kGravity}), std::invalid_argument);
}

TEST(ExactRitter, FrontRunsAtTwiceTheCelerityAndTheDepthVanishesThere) {
  const RitterSolution ritter({1.0, 0.0, 5.0, kGravity});
  const double t = 0.5, cl = std::sqrt(kGravity);
  EXPECT_DOUBLE_EQ(ritter.front_position(t), 5.0 + 2.0 * cl * t);
  EXPECT_NEAR(ritter.depth(ritter.front_position(t) - 1e-9, t), 0.0, 1e-12);
  EXPECT_EQ(ritter.depth(ritter.front_position(t) + 1e-9, t), 0.0);
  EXPECT_EQ(ritter.velocity(ritter.front_position(t) + 1e-9, t), 0.0);
  EXPECT_NEAR(ritter.velocity(ritter.front_position(t) - 1e-9, t), 2.0 * cl, 1e-8);
  // At the dam the depth is 4 hl / 9 and the velocity 2 cl / 3 for all t > 0 (Ritter 1892).
  EXPECT_NEAR(ritter.depth(5.0, t), 4.0 / 9.0, 1e-15);
  EXPECT_NEAR(ritter.velocity(5.0, t), 2.0 * cl / 3.0, 1e-15);
}

TEST(ExactRitter, IsTheLimitOfStokerAsTheRightDepthVanishes) {
  const RitterSolution ritter({1.0, 0.0, 0.0, kGravity});
  const StokerSolution stoker({1.0, 1e-9, 0.0, kGravity});
  const double t = 0.3;
  for (double x : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    EXPECT_NEAR(stoker.depth(x, t), ritter.depth(x, t), 1e-3) << "x = " << x;
    EXPECT_NEAR(stoker.velocity(x, t), ritter.velocity(x, t), 1e-2) << "x = " << x;
  }
}

TEST(ExactRitter, ConservesMass) {
  const double x0 = 5.0, begin = 0.0, end = 10.0;
  const RitterSolution ritter({1.0, 0.0, x0, kGravity});
  for (double t : {0.1, 0.5}) {
    const auto kinks = ritter.kinks(t);
    double mass = 0.0;
    std::vector<double> points{begin, kinks[0], kinks[1], end};
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      mass += integrate_adaptive([&](double x) { return ritter.depth(x, t); }, points[k],
                                 points[k + 1]);
    EXPECT_NEAR(mass, 1.0 * (x0 - begin), 1e-11) << "t = " << t;
  }
}

}  // namespace
}  // namespace seiche::test_support
