// Acceptance of xml_cases/dam_break_dry_1d.xml (issue 5): the dam break onto a dry bed (defaults
// of product.md: hl = 1 m, x0 = 5 m, L = 10 m, t = 0.5 s) with 100, 200 and 400 particles in the
// initial column, against Ritter's exact solution (tests/support/exact_solutions.hpp).
//
// L1 of depth (docs/numerics.md "Accuracy baselines") over [0, L]: the piecewise-linear
// interpolant of the particle depths up to the last particle, and a dry bed (depth 0) beyond it:
// past the last water column there is no water, and extending its depth over the dry bed (as for
// a wet end) would charge a front particle's depth over metres of dry channel.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "support/error_metrics.hpp"
#include "support/exact_solutions.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

constexpr double kLength = 10.0;
const test_support::DamBreakSetup kSetup{1.0, 0.0, 5.0, 9.81};
const std::vector<int> kColumnParticles{100, 200, 400};

struct DryFigures {
  double relative_l1 = 0.0;   ///< L1 / exact volume hl x0
  double last_particle = 0.0; ///< position of the front particle
  double front = 0.0;         ///< Ritter's front x0 + 2 sqrt(g hl) t
};

DryFigures run_dry(int particles) {
  const swe_test::RunResult& run = swe_test::run_case_once(
      "dam_break_dry_1d", {{"dx", "5/" + std::to_string(particles)}},
      "dam_break_dry_1d_N" + std::to_string(particles));
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  DryFigures figures;
  if (run.exit_code != 0) return figures;
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "dam_break_dry_1d");
  const test_support::RitterSolution ritter(kSetup);
  const test_support::PiecewiseLinear profile(frame.coordinate(0), frame.scalar.at("b"));
  const double last = profile.positions().back();
  const auto exact = [&](double x) { return ritter.depth(x, frame.time); };
  std::vector<double> kinks;
  for (double k : ritter.kinks(frame.time))
    if (k < last) kinks.push_back(k);
  const double wet_part = test_support::l1_error(profile, exact, 0.0, last, kinks);
  const double dry_part = last < ritter.front_position(frame.time)
                              ? test_support::integrate_adaptive(exact, last, kLength)
                              : 0.0;
  figures.relative_l1 = (wet_part + dry_part) / (kSetup.depth_left * kSetup.dam_position);
  figures.last_particle = last;
  figures.front = ritter.front_position(frame.time);
  EXPECT_NEAR(frame.time, 0.5, 1e-12);
  return figures;
}

TEST(SweDamBreakDry, RelativeL1UnderTwoPercentAt400ParticlesAndFallingWithResolution) {
  double previous = 1e300;
  for (int particles : kColumnParticles) {
    const DryFigures figures = run_dry(particles);
    std::printf("dam_break_dry_1d %d particles: L1 / volume = %.4f %%, front particle at %.4f m, "
                "Ritter front %.4f m (lag %.4f m)\n",
                particles, 100 * figures.relative_l1, figures.last_particle, figures.front,
                figures.front - figures.last_particle);
    EXPECT_LT(figures.relative_l1, previous) << particles << " particles";
    previous = figures.relative_l1;
  }
  EXPECT_LT(previous, 0.02);
}

// docs/numerics.md trap 4: the thin tip lags the exact front. The front particle is behind the exact
// front, gets closer with resolution, and at 400 particles is within 0.8 m of it (issue 22).
TEST(SweDamBreakDry, FrontParticleLagsRitterFrontLessWithResolution) {
  double previous_lag = 1e300;
  for (int particles : kColumnParticles) {
    const DryFigures figures = run_dry(particles);
    const double lag = figures.front - figures.last_particle;
    EXPECT_GT(lag, 0.0) << particles << " particles";
    EXPECT_LT(lag, previous_lag) << particles << " particles";
    previous_lag = lag;
  }
  EXPECT_LT(previous_lag, 0.8) << "front lag at 400 particles";
}

}  // namespace
